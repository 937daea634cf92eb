"""Client of the safety_cost_db node: service proxies and a readable table."""
import rospy
from geometry_msgs.msg import PoseStamped

from safe_locomotion.srv import (ExportDatabase, GetMaterialCost, ImportDatabase, ListMaterialCosts,
                                 RecordTrial, ResetDatabase, SetMaterialCost)


class SafetyCostClient:
    """Service proxies of one safety_cost_db node (default /safety_cost_db)."""

    def __init__(self, node='/safety_cost_db', timeout=30.0):
        self.node = node
        self.wait(timeout)
        self.get = rospy.ServiceProxy(node + '/get', GetMaterialCost)
        self.set = rospy.ServiceProxy(node + '/set', SetMaterialCost)
        self.list = rospy.ServiceProxy(node + '/list', ListMaterialCosts)
        self.record_trial = rospy.ServiceProxy(node + '/record_trial', RecordTrial)
        self.reset = rospy.ServiceProxy(node + '/reset', ResetDatabase)
        self.export = rospy.ServiceProxy(node + '/export', ExportDatabase)
        self.import_ = rospy.ServiceProxy(node + '/import', ImportDatabase)

    def wait(self, timeout=30.0):
        """Blocks until the node serves requests (raises rospy.ROSException after timeout [s])."""
        rospy.wait_for_service(self.node + '/list', timeout=timeout)

    def record(self, label, delta_force, delta_position, stiffness=0.0, x=0.0, source='python'):
        """Records one trial: dF [N], dP [m], k [N/m] (0 = dF/dP), foothold at (x, 0, 0) in map."""
        foothold = PoseStamped()
        foothold.header.frame_id = 'map'
        foothold.pose.position.x = x
        foothold.pose.orientation.w = 1.0
        return self.record_trial(label=label, foothold=foothold, delta_force=delta_force,
                                 delta_position=delta_position, stiffness=stiffness, source=source)

    def costs(self):
        """The table as {label: MaterialCost}."""
        return {m.label: m for m in self.list(include_trials=False, label='').table.materials}


def format_table(table, trials=()):
    """The table (MaterialCostArray) and optional trials as aligned text lines."""
    lines = ['safety costs (Eq. 6, w = %g, k_off = %.3g N/m):' % (table.weight, table.stiffness_offset),
             '  %-14s %9s %12s %12s %7s' % ('material', 'c_s', 'k [N/m]', 'spread', 'trials')]
    for m in table.materials:
        cost = ('%8.2f' % m.safety_cost) + ('*' if m.manual else ' ') if m.known else '  unknown'
        lines.append('  %-14s %s %12.4g %12.3g %7d' % (m.label, cost, m.stiffness, m.stiffness_spread,
                                                       m.trial_count))
    if any(m.manual for m in table.materials):
        lines.append('  (* manual cost)')
    for t in trials:
        lines.append('  trial %d %-12s dF %7.2f N  dP %6.2f mm  k %9.4g N/m  c_s %5.2f  (%s)'
                     % (t.id, t.label, t.delta_force, t.delta_position * 1e3, t.stiffness, t.safety_cost,
                        t.source))
    return lines
