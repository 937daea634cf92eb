#!/usr/bin/env python3
"""rostest: the Fig. 9 crossing through the real nodes. With every cost known in safety_cost_db,
footstep_planner plans from the robot's current soles (tf) to the fig9 goal; the plan crosses the
debris band on the metal frame; chidori_sim's execute_footsteps walks all of it: OK, every step
completed, no fall, every landing within 2 cm (the controller's own measure in the feedback), and
the final soles in the map (tf, through chidori_sim's map -> odom) within 2 cm of the last two
footsteps."""
import math
import unittest

import actionlib
import rospy
import rostest
import tf2_ros
from std_msgs.msg import Bool

from safe_locomotion.msg import ExecuteFootstepsAction, ExecuteFootstepsGoal, Footstep, Status
from safe_locomotion.srv import PlanFootsteps, PlanFootstepsRequest, SetMaterialCost, SetMaterialCostRequest

KNOWN_COSTS = {'floor': 0.0, 'debris': 0.0, 'board': 0.0, 'sponge': 8.59, 'metal_frame': 2.35}  # Table IV
GOAL = (3.0, 0.0)  # config/worlds/fig9.yaml
MAX_LANDING_ERROR = 0.02  # [m]


class Fig9WalkTest(unittest.TestCase):
    def setUp(self):
        rospy.init_node('test_fig9_walk')
        self.fallen = False
        rospy.Subscriber('/chidori_sim/fallen', Bool, self.on_fallen)
        self.tf = tf2_ros.Buffer(rospy.Duration(60.0))
        self.listener = tf2_ros.TransformListener(self.tf)
        self.landing_errors = []

    def on_fallen(self, msg):
        self.fallen = self.fallen or msg.data

    def on_feedback(self, feedback):
        if feedback.step_index > len(self.landing_errors):  # the previous step has landed
            self.landing_errors.append(feedback.position_error)

    def sole_in_map(self, frame):
        t = self.tf.lookup_transform('map', frame, rospy.Time(0), rospy.Duration(5.0)).transform.translation
        return (t.x, t.y, t.z)

    def test_the_plan_across_the_metal_frame_is_walked(self):
        rospy.wait_for_service('/safety_cost_db/set', 60.0)
        set_cost = rospy.ServiceProxy('/safety_cost_db/set', SetMaterialCost)
        for label, cost in KNOWN_COSTS.items():
            response = set_cost(SetMaterialCostRequest(label=label, mode=0, safety_cost=cost))
            self.assertEqual(response.status.code, Status.OK, label)
        client = actionlib.SimpleActionClient('execute_footsteps', ExecuteFootstepsAction)
        self.assertTrue(client.wait_for_server(rospy.Duration(60.0)))
        rospy.wait_for_service('/footstep_planner/plan_footsteps', 60.0)
        plan_footsteps = rospy.ServiceProxy('/footstep_planner/plan_footsteps', PlanFootsteps)
        # The planner takes the table from the database's latched topic: wait until it plans with it.
        deadline = rospy.Time.now() + rospy.Duration(30.0)
        while True:
            request = PlanFootstepsRequest(use_current_start=True, time_limit=60.0)
            request.goal.header.frame_id = 'map'
            request.goal.pose.position.x, request.goal.pose.position.y = GOAL
            request.goal.pose.orientation.w = 1.0
            plan = plan_footsteps(request)
            if plan.reaches_goal or rospy.Time.now() > deadline:
                break
            rospy.sleep(1.0)
        self.assertEqual(plan.status.code, Status.OK, plan.status.message)
        self.assertTrue(plan.reaches_goal, plan.status.message)
        steps = plan.full_plan.footsteps
        materials = [f.material for f in steps]
        self.assertIn('metal_frame', materials)
        self.assertNotIn('sponge', materials)

        client.send_goal(ExecuteFootstepsGoal(footsteps=plan.full_plan), feedback_cb=self.on_feedback)
        self.assertTrue(client.wait_for_result(rospy.Duration(240.0)), 'no result')
        result = client.get_result()
        rospy.loginfo('fig9 walk: %s after %d of %d steps, landings %s mm, materials %s', result.status.message,
                      result.steps_completed, len(steps), ['%.1f' % (1000 * e) for e in self.landing_errors], materials)
        self.assertEqual(result.status.code, Status.OK,
                         '%s after %d of %d steps' % (result.status.message, result.steps_completed, len(steps)))
        self.assertEqual(result.steps_completed, len(steps))
        self.assertFalse(self.fallen)
        for i, error in enumerate(self.landing_errors):
            self.assertLess(error, MAX_LANDING_ERROR, 'step %d' % i)
        last = {}
        for footstep in steps:
            last[footstep.leg] = footstep.pose.position
        rospy.sleep(1.0)
        for leg, frame in ((Footstep.LEFT, 'l_sole'), (Footstep.RIGHT, 'r_sole')):
            x, y, z = self.sole_in_map(frame)
            p = last[leg]
            error = math.sqrt((x - p.x) ** 2 + (y - p.y) ** 2 + (z - p.z) ** 2)
            rospy.loginfo('fig9 walk: %d steps, %s final %.1f mm from its footstep (x %.1f, y %.1f, z %.1f mm)', len(steps),
                          frame, 1000 * error, 1000 * (x - p.x), 1000 * (y - p.y), 1000 * (z - p.z))
            self.assertLess(error, MAX_LANDING_ERROR, frame)


if __name__ == '__main__':
    rostest.rosrun('safe_locomotion', 'fig9_walk', Fig9WalkTest)
