#!/usr/bin/env python3
"""rostest: paper section V-C (Fig. 9, Table IV) through the real nodes. Plan to the goal, walk the
plan up to the first unknown foothold, press the foot on it with ascertain_foothold (recorded),
replan; the sponge comes first, then the metal frame; their costs are Table IV's within 1.0 and
stored in safety_cost_db; the last plan crosses on the metal frame with nothing unknown; the robot
never falls."""
import unittest

import actionlib
import rospy
import rostest
from std_msgs.msg import Bool

from safe_locomotion.msg import ExecuteFootstepsAction, ExecuteFootstepsGoal, Status
from safe_locomotion.srv import (AscertainFoothold, AscertainFootholdRequest, GetMaterialCost, PlanFootsteps,
                                 PlanFootstepsRequest, SetMaterialCost, SetMaterialCostRequest)

KNOWN_GROUND = ('floor', 'debris', 'board')
TABLE_IV = {'sponge': 8.59, 'metal_frame': 2.35}  # c_s of the paper's Table IV
TOLERANCE = 1.0
GOAL = (3.0, 0.0)  # config/worlds/fig9.yaml


class Fig9AscertainmentTest(unittest.TestCase):
    def setUp(self):
        rospy.init_node('test_fig9_ascertainment')
        self.fallen = False
        rospy.Subscriber('/chidori_sim/fallen', Bool, self.on_fallen)

    def on_fallen(self, msg):
        self.fallen = self.fallen or msg.data

    def plan(self):
        # 2e6 expansions: the replan after both measurements, with the heuristic kept across the cost
        # rise (stale_heuristic_weight), hit the node's default 2e5 (the planner issue).
        request = PlanFootstepsRequest(use_current_start=True, time_limit=60.0, max_expansions=2000000)
        request.goal.header.frame_id = 'map'
        request.goal.pose.position.x, request.goal.pose.position.y = GOAL
        request.goal.pose.orientation.w = 1.0
        return self.plan_footsteps(request)

    def walk(self, footsteps):
        self.walker.send_goal(ExecuteFootstepsGoal(footsteps=footsteps))
        self.assertTrue(self.walker.wait_for_result(rospy.Duration(200.0)), 'no walk result')
        result = self.walker.get_result()
        self.assertEqual(result.status.code, Status.OK, result.status.message)
        self.assertEqual(result.steps_completed, len(footsteps.footsteps))

    def test_sponge_then_metal_frame(self):
        rospy.wait_for_service('/safety_cost_db/set', 60.0)
        set_cost = rospy.ServiceProxy('/safety_cost_db/set', SetMaterialCost)
        for label in KNOWN_GROUND:
            self.assertEqual(set_cost(SetMaterialCostRequest(label=label, mode=0, safety_cost=0.0)).status.code, Status.OK)
        get_cost = rospy.ServiceProxy('/safety_cost_db/get', GetMaterialCost)
        self.walker = actionlib.SimpleActionClient('execute_footsteps', ExecuteFootstepsAction)
        self.assertTrue(self.walker.wait_for_server(rospy.Duration(60.0)))
        rospy.wait_for_service('/footstep_planner/plan_footsteps', 60.0)
        self.plan_footsteps = rospy.ServiceProxy('/footstep_planner/plan_footsteps', PlanFootsteps)
        rospy.wait_for_service('/foothold_ascertainment/ascertain_foothold', 60.0)
        ascertain = rospy.ServiceProxy('/foothold_ascertainment/ascertain_foothold', AscertainFoothold)
        # The planner takes the table from the database's latched topic: wait until the ground is known.
        deadline = rospy.Time.now() + rospy.Duration(30.0)
        plan = self.plan()
        while plan.first_unknown.material in KNOWN_GROUND and rospy.Time.now() < deadline:
            rospy.sleep(1.0)
            plan = self.plan()

        ascertained = []
        for _ in range(len(TABLE_IV)):
            self.assertEqual(plan.status.code, Status.OK, plan.status.message)
            self.assertGreaterEqual(plan.first_unknown_index, 0, 'nothing unknown on the plan')
            material = plan.first_unknown.material
            self.walk(plan.footsteps)
            request = AscertainFootholdRequest(record=True)
            request.header = plan.full_plan.header
            request.target = plan.first_unknown
            response = ascertain(request)
            self.assertEqual(response.status.code, Status.OK, '%s: %s' % (material, response.status.message))
            self.assertTrue(response.result.recorded)
            cost = response.result.trial.safety_cost
            rospy.loginfo('fig9 ascertainment: %s k %.3g N/m c_s %.2f after %d steps', material,
                          response.result.trial.stiffness, cost, len(plan.footsteps.footsteps))
            ascertained.append((material, cost))
            stored = get_cost(label=material)
            self.assertEqual(stored.status.code, Status.OK)
            self.assertTrue(stored.material.known)
            self.assertAlmostEqual(stored.material.safety_cost, cost, delta=0.01)
            self.assertFalse(self.fallen)
            rospy.sleep(2.0)  # the database's new table reaches the planner
            plan = self.plan()

        self.assertEqual([m for m, _ in ascertained], ['sponge', 'metal_frame'])
        for material, cost in ascertained:
            self.assertAlmostEqual(cost, TABLE_IV[material], delta=TOLERANCE, msg=material)
        self.assertEqual(plan.status.code, Status.OK, plan.status.message)
        self.assertTrue(plan.reaches_goal)
        self.assertEqual(plan.first_unknown_index, -1)
        materials = [f.material for f in plan.full_plan.footsteps]
        self.assertIn('metal_frame', materials)
        self.assertNotIn('sponge', materials)
        self.assertFalse(self.fallen)


if __name__ == '__main__':
    rostest.rosrun('safe_locomotion', 'fig9_ascertainment', Fig9AscertainmentTest)
