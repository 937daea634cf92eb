#!/usr/bin/env python3
"""rostest (test/ros/pipeline_plan.test): launch/pipeline.launch in the Fig. 9 world. footstep_planner
has no scenario file (~world ""): its terrain is semantic_mapping's terrain cloud, built from the
simulated cameras through material_segmentation. With floor, debris and board known safe in the
database and the sponge and metal frame unknown, a plan from the robot's stance (tf) to the goal
(3, 0) goes for the sponge and is cut right before it (Fig. 9 a-c), its steps on known floor."""
import time
import unittest

import rospy
import rostest
from geometry_msgs.msg import PoseStamped
from sensor_msgs.msg import PointCloud2

from safe_locomotion.msg import Status
from safe_locomotion.srv import PlanFootsteps, PlanFootstepsRequest, SetMaterialCost, SetMaterialCostRequest

TERRAIN_WAIT = 120.0  # [s] wall time for the terrain to reach past the debris band
PLAN_WAIT = 90.0      # [s] wall time of replanning until the first plan is the paper's


class PipelinePlan(unittest.TestCase):
    def test_plans_on_the_perceived_terrain_to_the_sponge(self):
        self.assertEqual(rospy.get_param('/footstep_planner/world'), '', 'the planner must not read the scenario')
        rospy.wait_for_service('/safety_cost_db/set', 60.0)
        set_cost = rospy.ServiceProxy('/safety_cost_db/set', SetMaterialCost)
        for label in ('floor', 'debris', 'board'):
            r = set_cost(SetMaterialCostRequest(label=label, mode=SetMaterialCostRequest.BY_COST, safety_cost=0.0))
            self.assertEqual(r.status.code, Status.OK, r.status.message)

        # The terrain cloud reaches the floor behind the debris band (x > 2 m).
        deadline = time.time() + TERRAIN_WAIT
        far = 0
        while time.time() < deadline and far < 500:
            try:
                cloud = rospy.wait_for_message('/semantic_mapping/terrain_cloud', PointCloud2, 5.0)
            except rospy.ROSException:
                continue
            self.assertEqual(cloud.header.frame_id, 'map')
            far = sum(1 for x, in self._xs(cloud) if x > 2.0)
        self.assertGreaterEqual(far, 500, 'the terrain never reached past the debris band')

        rospy.wait_for_service('/footstep_planner/plan_footsteps', 30.0)
        plan = rospy.ServiceProxy('/footstep_planner/plan_footsteps', PlanFootsteps)
        request = PlanFootstepsRequest(use_current_start=True, time_limit=30.0)  # the choice, not the time
        request.goal = PoseStamped()
        request.goal.header.frame_id = 'map'
        request.goal.pose.position.x = 3.0
        request.goal.pose.orientation.w = 1.0
        deadline = time.time() + PLAN_WAIT
        while True:
            r = plan(request)
            rospy.loginfo('plan: %s (%s), %d steps, first unknown %d (%s)', r.status.code, r.status.message,
                          len(r.footsteps.footsteps), r.first_unknown_index, r.first_unknown.material)
            if (r.status.code == Status.OK and r.first_unknown.material == 'sponge') or time.time() > deadline:
                break
            time.sleep(2.0)
        self.assertEqual(r.status.code, Status.OK, r.status.message)
        self.assertEqual(r.first_unknown.material, 'sponge')
        self.assertFalse(r.first_unknown.known)
        self.assertEqual(len(r.footsteps.footsteps), r.first_unknown_index, 'cut right before the sponge')
        self.assertGreater(len(r.full_plan.footsteps), r.first_unknown_index, 'the full plan goes on to the goal')
        for step in r.footsteps.footsteps:
            self.assertTrue(step.known)
            self.assertEqual(step.material, 'floor')
            self.assertLess(step.pose.position.x, 1.2, 'before the debris band')

    @staticmethod
    def _xs(cloud):
        import sensor_msgs.point_cloud2 as pc2
        return pc2.read_points(cloud, field_names=('x',), skip_nans=True)


if __name__ == '__main__':
    rospy.init_node('test_pipeline_plan')
    rostest.rosrun('safe_locomotion', 'test_pipeline_plan', PipelinePlan)
