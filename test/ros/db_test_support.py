"""What the safety_cost_db rostests share beyond the client: killing the node by pid and waiting for
roslaunch to respawn it."""
import os
import signal
import time
import xmlrpc.client

import rosgraph
import rosnode
from safe_locomotion.safety_cost_client import SafetyCostClient as DbClient  # noqa: F401 (re-export)


def node_pid(node):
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
