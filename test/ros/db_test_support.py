"""Helpers shared by the safety_cost_db rostests: service proxies and killing the node by pid."""
import os
import signal
import time
import xmlrpc.client

import rosgraph
import rosnode
import rospy
from geometry_msgs.msg import PoseStamped

from safe_locomotion.srv import (ExportDatabase, GetMaterialCost, ImportDatabase, ListMaterialCosts,
                                 RecordTrial, ResetDatabase, SetMaterialCost)

NODE = '/safety_cost_db'


class DbClient:
    """Service proxies of one safety_cost_db node."""

    def __init__(self, node=NODE, timeout=30.0):
        self.node = node
        self.wait(timeout)
        self.get = rospy.ServiceProxy(node + '/get', GetMaterialCost, persistent=False)
        self.set = rospy.ServiceProxy(node + '/set', SetMaterialCost)
        self.list = rospy.ServiceProxy(node + '/list', ListMaterialCosts)
        self.record_trial = rospy.ServiceProxy(node + '/record_trial', RecordTrial)
        self.reset = rospy.ServiceProxy(node + '/reset', ResetDatabase)
        self.export = rospy.ServiceProxy(node + '/export', ExportDatabase)
        self.import_ = rospy.ServiceProxy(node + '/import', ImportDatabase)

    def wait(self, timeout=30.0):
        rospy.wait_for_service(self.node + '/record_trial', timeout=timeout)

    def record(self, label, delta_force, delta_position, stiffness=0.0, x=0.0):
        foothold = PoseStamped()
        foothold.header.frame_id = 'map'
        foothold.pose.position.x = x
        foothold.pose.orientation.w = 1.0
        return self.record_trial(label=label, foothold=foothold, delta_force=delta_force,
                                 delta_position=delta_position, stiffness=stiffness, source='rostest')

    def costs(self):
        return {m.label: m for m in self.list(include_trials=False, label='').table.materials}


def node_pid(node=NODE):
    """Process id of a running node, from its XML-RPC API."""
    uri = rosnode.get_api_uri(rosgraph.Master('/db_test'), node, skip_cache=True)
    _, _, pid = xmlrpc.client.ServerProxy(uri).getPid('/db_test')
    return pid


def kill_and_wait_for_respawn(client, timeout=30.0):
    """SIGKILL the node (no clean shutdown) and wait until roslaunch has respawned it."""
    old_pid = node_pid(client.node)
    os.kill(old_pid, signal.SIGKILL)
    deadline = time.time() + timeout
    while time.time() < deadline:
        time.sleep(0.2)
        try:
            pid = node_pid(client.node)
        except Exception:  # the master still holds the dead node's URI for a moment
            continue
        if pid != old_pid:
            client.wait(timeout)
            return pid
    raise AssertionError('node %s was not respawned within %.0f s' % (client.node, timeout))
