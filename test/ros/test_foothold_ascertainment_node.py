#!/usr/bin/env python3
"""rostest: foothold_ascertainment presses the simulated robot's right sole on a board block through
the driver's topics, returns Table III's board stiffness within 25 % and stores it through
safety_cost_db's record_trial; the action gives feedback at >= 10 Hz (simulated time); a target out
of reach is refused before the robot moves; hostile requests (NaN, inf, zero or non-unit quaternions,
an unknown leg or frame, 1e300 m) are refused within 1 s with their status; the robot never falls."""
import math
import threading
import time
import unittest

import actionlib
import rospy
import rostest
from geometry_msgs.msg import Pose
from std_msgs.msg import Bool

from safe_locomotion.msg import (AscertainFootholdAction, AscertainFootholdGoal, AscertainmentSample, Footstep,
                                 Status)
from safe_locomotion.srv import AscertainFoothold, AscertainFootholdRequest, GetMaterialCost, ResetDatabase

BOARD_K = 1.41e4  # Table III, whole contact [N/m]


def target(x, y, z, material='board'):
    step = Footstep()
    step.leg = Footstep.RIGHT
    step.pose = Pose()
    step.pose.position.x, step.pose.position.y, step.pose.position.z = x, y, z
    step.pose.orientation.w = 1.0
    step.material = material
    return step


class FootholdAscertainmentTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('test_foothold_ascertainment')
        cls.fallen = False
        cls.samples = 0
        rospy.Subscriber('/chidori_sim/fallen', Bool, cls._fallen)
        rospy.Subscriber('/foothold_ascertainment/time_series', AscertainmentSample, cls._sample)
        rospy.wait_for_service('/foothold_ascertainment/ascertain_foothold', timeout=60.0)
        cls.ascertain = rospy.ServiceProxy('/foothold_ascertainment/ascertain_foothold', AscertainFoothold)
        cls.get_cost = rospy.ServiceProxy('/safety_cost_db/get', GetMaterialCost)
        rospy.wait_for_service('/safety_cost_db/reset', timeout=60.0)
        rospy.ServiceProxy('/safety_cost_db/reset', ResetDatabase)(confirm=True, label='')  # a database of this run only
        # Let the robot stand (the controller starts 0.2 s in and settles).
        rospy.sleep(3.0)

    @classmethod
    def _fallen(cls, message):
        cls.fallen = cls.fallen or message.data

    @classmethod
    def _sample(cls, message):
        cls.samples += 1

    def call(self, step, record):
        request = AscertainFootholdRequest()
        request.header.frame_id = 'odom'
        request.target = step
        request.record = record
        for _ in range(20):  # the robot may still be settling: ROBOT_NOT_READY until it stands
            response = self.ascertain(request)
            if response.status.code != Status.ROBOT_NOT_READY:
                return response
            rospy.sleep(1.0)
        return response

    def test_0_hostile_requests_are_refused_at_once(self):
        """Each refused before the robot moves, with its status, within 1 s; the robot never falls."""
        def step(x=0.28, y=-0.1, z=0.03, quaternion=(0.0, 0.0, 0.0, 1.0), leg=Footstep.RIGHT):
            s = target(x, y, z)
            s.leg = leg
            o = s.pose.orientation
            o.x, o.y, o.z, o.w = quaternion
            return s
        rows = [
            ('leg 7', step(leg=7), 'odom', Status.INVALID_ARGUMENT),
            ('NaN x', step(x=float('nan')), 'odom', Status.INVALID_ARGUMENT),
            ('inf z', step(z=float('inf')), 'odom', Status.INVALID_ARGUMENT),
            ('zero quaternion', step(quaternion=(0.0, 0.0, 0.0, 0.0)), 'odom', Status.INVALID_ARGUMENT),
            ('quaternion of norm 2', step(quaternion=(0.0, 0.0, 0.0, 2.0)), 'odom', Status.INVALID_ARGUMENT),
            ('NaN quaternion', step(quaternion=(float('nan'), 0.0, 0.0, 1.0)), 'odom', Status.INVALID_ARGUMENT),
            ('unknown frame', step(), 'nowhere', Status.UNKNOWN_FRAME),
            ('1e300 m ahead', step(x=1e300), 'odom', Status.UNREACHABLE_STEP),
            ('1 m below', step(z=-1.0), 'odom', Status.UNREACHABLE_STEP),
        ]
        for name, footstep, frame, expected in rows:
            request = AscertainFootholdRequest()
            request.header.frame_id = frame
            request.target = footstep
            request.record = True
            for _ in range(20):  # until the robot stands (ROBOT_NOT_READY before)
                sent = time.monotonic()
                response = self.ascertain(request)
                elapsed = time.monotonic() - sent
                if response.status.code != Status.ROBOT_NOT_READY:
                    break
                rospy.sleep(1.0)
            self.assertEqual(response.status.code, expected, '%s: %s' % (name, response.status.message))
            self.assertLess(elapsed, 1.0, name)
            self.assertFalse(self.fallen, name)

    def test_1_unreachable_target_is_refused(self):
        response = self.call(target(0.8, -0.1, 0.03), False)
        self.assertEqual(response.status.code, Status.UNREACHABLE_STEP, response.status.message)

    def test_2_service_measures_and_records_the_board(self):
        response = self.call(target(0.28, -0.1, 0.03), True)
        self.assertEqual(response.status.code, Status.OK, response.status.message)
        k = response.result.trial.stiffness
        self.assertLess(abs(k / BOARD_K - 1.0), 0.25, 'k = %g N/m' % k)
        self.assertTrue(response.result.recorded)
        self.assertGreater(response.result.trial.id, 0)
        self.assertEqual(len(response.result.stage_durations), 7)
        self.assertAlmostEqual(response.result.stage_durations[4], 5.0, delta=0.05)  # the check window
        cost = self.get_cost(label='board')
        self.assertEqual(cost.status.code, Status.OK)
        self.assertTrue(cost.material.known)
        self.assertAlmostEqual(response.result.trial.safety_cost, -5.0 * math.log(k / 4.5e4), delta=0.01)
        self.assertAlmostEqual(cost.material.safety_cost, response.result.trial.safety_cost, delta=0.01)
        self.assertGreater(self.samples, 2000, 'the time series was published')
        self.assertFalse(self.fallen)

    def test_3_action_gives_feedback_at_10_hz(self):
        client = actionlib.SimpleActionClient('/foothold_ascertainment/ascertain_foothold', AscertainFootholdAction)
        self.assertTrue(client.wait_for_server(rospy.Duration(30.0)))
        stamps = []
        stages = set()
        lock = threading.Lock()

        def feedback(message):
            with lock:
                stamps.append(rospy.Time.now().to_sec())
                stages.add(message.stage)

        goal = AscertainFootholdGoal()
        goal.header.frame_id = 'odom'
        goal.target = target(0.28, -0.1, 0.03)
        goal.record = False
        client.send_goal(goal, feedback_cb=feedback)
        self.assertTrue(client.wait_for_result(rospy.Duration(200.0)))
        result = client.get_result()
        self.assertEqual(result.status.code, Status.OK, result.status.message)
        self.assertFalse(result.result.recorded)
        with lock:
            self.assertEqual(stages, set(range(1, 8)))
            duration = stamps[-1] - stamps[0]
            self.assertGreater(len(stamps) / duration, 9.5, '%d feedback messages in %.1f s' % (len(stamps), duration))
        self.assertFalse(self.fallen)


    def test_4_reconfigure_refuses_what_breaks_eq4(self):
        from dynamic_reconfigure.client import Client
        client = Client('/foothold_ascertainment', timeout=10.0)
        config = client.update_configuration({'forward_limit': 0.1})  # not < x_f^mgn = 0.09
        self.assertAlmostEqual(config['forward_limit'], 0.04, delta=1e-9)
        config = client.update_configuration({'wait_time': 4.0})
        self.assertAlmostEqual(config['wait_time'], 4.0, delta=1e-9)
        client.update_configuration({'wait_time': 5.0})


if __name__ == '__main__':
    rostest.rosrun('safe_locomotion', 'foothold_ascertainment', FootholdAscertainmentTest)
