#!/usr/bin/env python3
"""rostest: hostile requests to every service, action and command topic of chidori_sim, each with its
expected status code (test/ros/hostile_chidori_sim.test).

execute_footsteps, ~reset, ~step, stance_command and joint_references get a table of hostile requests.
After every one: the node is alive and answering, the simulator's clock still runs, a refused goal
left the robot where it stood (its joints) and the walk in progress going on, and the answer came
within the documented limit (docs/simulation.md, "Limits of a request"):

- execute_footsteps: a refused goal is answered within REFUSE_LIMIT of wall time; a cancel is taken
  within CANCEL_LIMIT (the goal PREEMPTING, or PREEMPTED at once when it was not walking yet);
- ~reset and ~step (command only): within CALL_LIMIT.

Then the regressions of the issue "Hostile input and faults": a goal replaced by a newer one ends
PREEMPTED with its code and message and the newer one is walked and reported; goals after a reset are
not RECALLED; 10^5 footsteps are refused at once while the clock runs.

~random_goals randomised goals follow (a few in scripts/test, more in scripts/soak --fuzz), drawn
(seed ~seed) from the same hostile and valid values and held to the same invariants.
"""
import math
import os
import random
import tempfile
import threading
import time
import unittest

import actionlib
import rosnode
import rospy
import rostest
from actionlib_msgs.msg import GoalStatus
from geometry_msgs.msg import Pose
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import JointState

from safe_locomotion.msg import (ExecuteFootstepsAction, ExecuteFootstepsGoal, Footstep, StanceCommand,
                                 Status)
from safe_locomotion.srv import ResetSimulation, StepSimulation, StepSimulationRequest

NODE = '/chidori_sim'
REFUSE_LIMIT = 0.5   # [s] wall time: a refused goal is answered within this
CANCEL_LIMIT = 0.1   # [s] wall time: a cancel is taken within this
CALL_LIMIT = 5.0     # [s] wall time: ~reset and a ~step command answer within this
MAX_FOOTSTEPS = 1000  # the documented maximum per goal
STILL = 0.02         # [rad] a refused goal moves no joint by more (a walk's first shift moves ~0.1 rad)
NAN, INF = math.nan, math.inf

OK = Status.OK
INVALID = Status.INVALID_ARGUMENT
UNKNOWN_FRAME = Status.UNKNOWN_FRAME
NOT_FOUND = Status.NOT_FOUND
BUSY = Status.BUSY
PREEMPTED = Status.PREEMPTED
UNREACHABLE = Status.UNREACHABLE_STEP
NOT_READY = Status.ROBOT_NOT_READY
FELL = Status.FALL_DETECTED
# The codes execute_footsteps may answer with (action/ExecuteFootsteps.action).
DOCUMENTED = {OK, INVALID, UNKNOWN_FRAME, PREEMPTED, UNREACHABLE, NOT_READY, FELL}


def yaw_of(q):
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


def footstep(leg, x, y, z=0.0, yaw=0.0, quaternion=None, step_time=0.0, swing_height=0.0):
    f = Footstep()
    f.leg = leg
    f.pose.position.x, f.pose.position.y, f.pose.position.z = x, y, z
    if quaternion is None:
        quaternion = (0.0, 0.0, math.sin(yaw / 2.0), math.cos(yaw / 2.0))
    f.pose.orientation.x, f.pose.orientation.y, f.pose.orientation.z, f.pose.orientation.w = quaternion
    f.dimensions.x, f.dimensions.y = 0.22, 0.13
    f.step_time = step_time
    f.swing_height = swing_height
    return f


def printable(text):
    """True when the text decoded cleanly: no replacement character, no control character."""
    return '\ufffd' not in text and not any(ord(c) < 0x20 or ord(c) == 0x7f for c in text)


class Latest:
    def __init__(self, topic, kind):
        self.lock = threading.Lock()
        self.message = None
        self.subscriber = rospy.Subscriber(topic, kind, self._received, queue_size=5)

    def _received(self, message):
        with self.lock:
            self.message = message

    def get(self):
        with self.lock:
            return self.message


class TestHostileChidoriSim(unittest.TestCase):
    current = ''  # the row being run, for the messages

    @classmethod
    def setUpClass(cls):
        rospy.init_node('test_hostile_chidori_sim')
        cls.clock = Latest('/clock', Clock)
        cls.joints = Latest('/joint_states', JointState)
        cls.client = actionlib.ActionClient('execute_footsteps', ExecuteFootstepsAction)
        assert cls.client.wait_for_server(rospy.Duration(60.0)), 'no execute_footsteps server'
        cls.reset = rospy.ServiceProxy(NODE + '/reset', ResetSimulation)
        cls.step = rospy.ServiceProxy(NODE + '/step', StepSimulation)
        cls.reset.wait_for_service(30.0)
        cls.stance = rospy.Publisher('stance_command', StanceCommand, queue_size=10)
        cls.references = rospy.Publisher('joint_references', JointState, queue_size=10)
        cls.scratch = tempfile.mkdtemp(prefix='hostile_sim_', dir=rospy.get_param('~scratch_dir', '/tmp'))
        cls.slowest = {}
        # actionlib's connection race: the server's status arrives before it hears our goal topic.
        time.sleep(1.0)

    # ---- helpers ----

    def note(self, what, elapsed):
        if elapsed > self.slowest.get(what, (0.0, ''))[0]:
            self.slowest[what] = (elapsed, self.current)

    def sim_time(self):
        message = self.clock.get()
        return message.clock.to_sec() if message else 0.0

    def assert_alive(self, name):
        self.assertTrue(rosnode.rosnode_ping(NODE, max_count=1), '%s: chidori_sim died' % name)
        before = self.sim_time()
        deadline = time.monotonic() + 3.0
        while time.monotonic() < deadline and self.sim_time() <= before + 0.005:
            time.sleep(0.005)
        self.assertGreater(self.sim_time(), before + 0.005, '%s: the simulator clock stopped' % name)

    def joint_positions(self):
        message = self.joints.get()
        self.assertIsNotNone(message, 'no joint_states')
        return dict(zip(message.name, message.position))

    def wait_sim(self, seconds):
        target = self.sim_time() + seconds
        deadline = time.monotonic() + 30.0
        while self.sim_time() < target and time.monotonic() < deadline:
            time.sleep(0.005)

    def send(self, goal, limit=None, wait=120.0):
        """Sends a goal and waits for its result; returns (handle, wall seconds to the result)."""
        started = time.monotonic()
        handle = self.client.send_goal(goal)
        deadline = started + (limit * 20 if limit else wait)
        while handle.get_comm_state() != actionlib.CommState.DONE and time.monotonic() < deadline:
            time.sleep(0.002)
        elapsed = time.monotonic() - started
        self.assertEqual(handle.get_comm_state(), actionlib.CommState.DONE, '%s: no result' % self.current)
        return handle, elapsed

    def result_of(self, handle):
        result = handle.get_result()
        self.assertIsNotNone(result, '%s: no result message' % self.current)
        self.assertIn(result.status.code, DOCUMENTED, '%s: undocumented code %d' % (self.current, result.status.code))
        self.assertTrue(printable(result.status.message), '%s: message not printable: %r'
                        % (self.current, result.status.message))
        return result

    def soles(self):
        """The estimated soles (odom) as a refused goal reports them: (x, y, z, yaw) for left, right."""
        probe = self.goal([footstep(Footstep.RIGHT, 1e300, 0.0)])  # well-formed, far outside the envelope
        handle, _ = self.send(probe, limit=REFUSE_LIMIT)
        result = self.result_of(handle)
        self.assertEqual(result.status.code, UNREACHABLE, result.status.message)
        return [(s.pose.position.x, s.pose.position.y, s.pose.position.z, yaw_of(s.pose.orientation))
                for s in (result.left_sole, result.right_sole)]

    def in_place(self, soles, **kwargs):
        """Both feet stepping where they stand (in the envelope), right first."""
        (lx, ly, lz, lyaw), (rx, ry, rz, ryaw) = soles
        return [footstep(Footstep.RIGHT, rx, ry, rz, ryaw, **kwargs), footstep(Footstep.LEFT, lx, ly, lz, lyaw, **kwargs)]

    def goal(self, steps, frame='odom', step_time=0.0, double_support_ratio=0.0, swing_height=0.0):
        g = ExecuteFootstepsGoal()
        g.footsteps.header.frame_id = frame
        g.footsteps.footsteps = steps
        g.step_time, g.double_support_ratio, g.swing_height = step_time, double_support_ratio, swing_height
        return g

    def refused(self, name, goal, expected):
        """One refused row: code, message, time, the robot stood still, node alive."""
        self.current = name
        before = self.joint_positions()
        handle, elapsed = self.send(goal, limit=REFUSE_LIMIT)
        self.note('execute_footsteps refused', elapsed)
        result = self.result_of(handle)
        self.assertEqual(result.status.code, expected, '%s: %s' % (name, result.status.message))
        self.assertTrue(result.status.message, '%s: refused without a message' % name)
        self.assertEqual(handle.get_goal_status(), GoalStatus.ABORTED, name)
        self.assertEqual(result.steps_completed, 0, name)
        self.assertLess(elapsed, REFUSE_LIMIT, '%s: answered after %.3f s' % (name, elapsed))
        self.wait_sim(0.3)
        after = self.joint_positions()
        moved = max(abs(after[j] - before[j]) for j in before)
        self.assertLess(moved, STILL, '%s: the robot moved (%.3f rad)' % (name, moved))
        self.assert_alive(name)

    def walk(self, name, goal, expected_steps):
        self.current = name
        handle, _ = self.send(goal)
        result = self.result_of(handle)
        self.assertEqual(result.status.code, OK, '%s: %s' % (name, result.status.message))
        self.assertEqual(handle.get_goal_status(), GoalStatus.SUCCEEDED, name)
        self.assertEqual(result.steps_completed, expected_steps, name)
        return result

    def call(self, name, proxy, request, expected):
        self.current = name
        started = time.monotonic()
        try:
            response = proxy(**request)
        except rospy.ServiceException as error:
            self.fail('%s: the service failed instead of answering with a status: %s' % (name, error))
        elapsed = time.monotonic() - started
        self.note(proxy.resolved_name, elapsed)
        self.assertEqual(response.status.code, expected, '%s: %s' % (name, response.status.message))
        self.assertTrue(printable(response.status.message), '%s: message not printable: %r'
                        % (name, response.status.message))
        if expected != OK:
            self.assertTrue(response.status.message, '%s: refused without a message' % name)
        self.assertLess(elapsed, CALL_LIMIT, '%s: answered after %.3f s' % (name, elapsed))
        return response

    def wait_ready(self):
        """After a reset: the controller runs again (a goal is no longer ROBOT_NOT_READY)."""
        deadline = time.monotonic() + 60.0
        # Well-formed but far outside the envelope: ROBOT_NOT_READY until the controller runs, then
        # UNREACHABLE_STEP (an empty goal is INVALID_ARGUMENT whether the robot is ready or not).
        probe = self.goal([footstep(Footstep.RIGHT, 1e300, 0.0)])
        while time.monotonic() < deadline:
            handle, _ = self.send(probe, limit=REFUSE_LIMIT)
            self.assertEqual(handle.get_goal_status(), GoalStatus.ABORTED, 'a goal after the reset was not taken')
            if handle.get_result().status.code != NOT_READY:
                return
            self.wait_sim(0.2)
        self.fail('the controller did not start after the reset')

    # ---- the tables ----

    def goal_rows(self, soles):
        rows = []
        (lx, ly, lz, lyaw), (rx, ry, rz, ryaw) = soles
        R, L = Footstep.RIGHT, Footstep.LEFT
        good = self.in_place(soles)
        rows += [
            ('no footsteps', self.goal([]), INVALID),
            ('%d footsteps (one more than the maximum)' % (MAX_FOOTSTEPS + 1), self.goal(good * 501), INVALID),
            ('leg 2', self.goal([footstep(2, rx, ry)]), INVALID),
            ('leg 255', self.goal([footstep(255, rx, ry)]), INVALID),
            ('unknown frame', self.goal(good, frame='nowhere'), UNKNOWN_FRAME),
            ('frame with NUL', self.goal(good, frame='odom\0x'), UNKNOWN_FRAME),
            ('frame of 100 kB', self.goal(good, frame='f' * 100000), UNKNOWN_FRAME),
            ('frame with non-ASCII text', self.goal(good, frame='\u00e4\u00f6\u00fc'), UNKNOWN_FRAME),
        ]
        for value in (NAN, INF, -INF):
            for axis in range(3):
                position = [rx, ry, rz]
                position[axis] = value
                rows.append(('position[%d] = %r' % (axis, value), self.goal([footstep(R, *position)] + good[1:]),
                             INVALID))
        for quaternion, what in (((0, 0, 0, 0), 'zero (was walked as yaw 0)'), ((NAN, 0, 0, 1), 'NaN'),
                                 ((0, 0, 0, 2), 'norm 2'), ((1e300, 0, 0, 1), '1e300'), ((0, 0, 0, 1e-9), 'tiny')):
            rows.append(('quaternion %s' % what, self.goal([footstep(R, rx, ry, rz, quaternion=quaternion)]), INVALID))
        for value in (NAN, -1.0, -1e-9, 10.001, 1e4, 1e300, INF):
            rows.append(('step_time %r (1e4 and 1e300 walked forever)' % value, self.goal(good, step_time=value), INVALID))
            rows.append(('footstep step_time %r' % value, self.goal(self.in_place(soles, step_time=value)), INVALID))
        for value in (NAN, -0.1, 1.0, 1.5, 1e300):
            rows.append(('double_support_ratio %r (was UNREACHABLE_STEP or the default)' % value,
                         self.goal(good, double_support_ratio=value), INVALID))
        for value in (NAN, -0.01, 0.26, 2.0, 1e300):
            rows.append(('swing_height %r (2 m and 1e300 fell)' % value, self.goal(good, swing_height=value), INVALID))
            rows.append(('footstep swing_height %r' % value, self.goal(self.in_place(soles, swing_height=value)),
                         INVALID))
        # Outside the step envelope (config/chidori_footsteps.yaml): refused before the robot moves.
        rows += [
            ('0.50 m forward (fell)', self.goal([footstep(R, rx + 0.50, ry, rz, ryaw)]), UNREACHABLE),
            ('0.59 m forward (fell)', self.goal([footstep(R, rx + 0.59, ry, rz, ryaw)]), UNREACHABLE),
            ('0.2 m backward', self.goal([footstep(R, rx - 0.2, ry, rz, ryaw)]), UNREACHABLE),
            ('crossed feet (fell 1 in 2)', self.goal([footstep(R, rx, ly + 0.05, rz, ryaw)]), UNREACHABLE),
            ('feet 0.5 m apart', self.goal([footstep(R, rx, ly - 0.5, rz, ryaw)]), UNREACHABLE),
            ('90 deg turn in one step', self.goal([footstep(R, rx, ry, rz, ryaw - math.pi / 2)]), UNREACHABLE),
            ('0.2 m up', self.goal([footstep(R, rx, ry, rz + 0.2, ryaw)]), UNREACHABLE),
            ('0.2 m down', self.goal([footstep(R, rx, ry, rz - 0.2, ryaw)]), UNREACHABLE),
            ('1e300 m away', self.goal([footstep(R, 1e300, ry, rz, ryaw)]), UNREACHABLE),
            ('a valid step then a 0.5 m one', self.goal(good + [footstep(R, rx + 0.5, ry, rz, ryaw)]), UNREACHABLE),
        ]
        return rows

    def test_1_execute_footsteps_table(self):
        self.current = 'first soles'
        soles = self.soles()
        rows = self.goal_rows(soles)
        started = time.monotonic()
        for name, goal, expected in rows:
            self.refused(name, goal, expected)
        rospy.loginfo('execute_footsteps table: %d rows in %.1f s; slowest %s', len(rows), time.monotonic() - started,
                      self.slowest)
        # After all that, a valid goal walks.
        self.walk('a valid goal after the table', self.goal(self.in_place(soles)), 2)

    def test_2_huge_goal_does_not_stop_the_clock(self):
        soles = self.soles()
        self.current = '10^5 footsteps'
        before = self.sim_time()
        handle, elapsed = self.send(self.goal(self.in_place(soles) * 50000), limit=REFUSE_LIMIT)
        result = self.result_of(handle)
        self.assertEqual(result.status.code, INVALID, result.status.message)
        self.assertIn('at most %d' % MAX_FOOTSTEPS, result.status.message)
        rospy.loginfo('10^5 footsteps refused after %.3f s (limit %.1f s)', elapsed, REFUSE_LIMIT)
        self.assertLess(elapsed, REFUSE_LIMIT * 4, 'the 10 MB goal took %.3f s' % elapsed)  # its transfer included
        self.assert_alive(self.current)
        self.assertGreater(self.sim_time(), before)
        # The largest goal is taken and cancelled at once; the clock runs while it walks.
        many = self.in_place(soles) * (MAX_FOOTSTEPS // 2)
        self.current = '%d footsteps, cancelled' % MAX_FOOTSTEPS
        handle = self.client.send_goal(self.goal(many))
        self.wait_sim(2.0)
        self.assert_alive(self.current)
        self.cancel_and_wait(handle, must_be_walking=True)

    def cancel_and_wait(self, handle, must_be_walking=False):
        """Cancels a goal: PREEMPTING or PREEMPTED within CANCEL_LIMIT, then PREEMPTED standing."""
        while handle.get_goal_status() == GoalStatus.PENDING and handle.get_comm_state() != actionlib.CommState.DONE:
            time.sleep(0.002)
        if must_be_walking:
            self.assertEqual(handle.get_goal_status(), GoalStatus.ACTIVE, self.current)
        started = time.monotonic()
        handle.cancel()
        while handle.get_goal_status() not in (GoalStatus.PREEMPTING, GoalStatus.PREEMPTED, GoalStatus.RECALLED) \
                and time.monotonic() < started + 5.0:
            time.sleep(0.001)
        taken = time.monotonic() - started
        self.note('cancel taken', taken)
        self.assertLess(taken, CANCEL_LIMIT, '%s: the cancel was taken after %.3f s' % (self.current, taken))
        deadline = time.monotonic() + 60.0
        while handle.get_comm_state() != actionlib.CommState.DONE and time.monotonic() < deadline:
            time.sleep(0.005)
        result = self.result_of(handle)
        self.assertEqual(result.status.code, PREEMPTED, '%s: %s' % (self.current, result.status.message))
        self.assertEqual(handle.get_goal_status(), GoalStatus.PREEMPTED, self.current)
        self.assertIn('cancelled', result.status.message)
        rospy.loginfo('%s: cancel taken after %.4f s, result "%s"', self.current, taken, result.status.message)
        return result

    def test_3_replace_refuse_and_cancel_while_walking(self):
        soles = self.soles()
        (lx, ly, lz, lyaw), (rx, ry, rz, ryaw) = soles
        walk = self.goal(self.in_place(soles) * 3)
        # A refused goal does not disturb the walk in progress.
        self.current = 'a hostile goal while walking'
        first = self.client.send_goal(walk)
        self.wait_sim(2.0)
        handle, elapsed = self.send(self.goal(self.in_place(soles, step_time=NAN)), limit=REFUSE_LIMIT)
        self.assertEqual(self.result_of(handle).status.code, INVALID)
        self.assertLess(elapsed, REFUSE_LIMIT)
        deadline = time.monotonic() + 120.0
        while first.get_comm_state() != actionlib.CommState.DONE and time.monotonic() < deadline:
            time.sleep(0.01)
        result = self.result_of(first)
        self.assertEqual(result.status.code, OK, 'the walk was disturbed: %s' % result.status.message)
        self.assertEqual(result.steps_completed, 6)
        # Replaced: the first ends PREEMPTED with its code and a message once it stands (it was
        # code 0 and an empty message), the second is walked and reported.
        self.current = 'a goal replaced by a second one'
        first = self.client.send_goal(walk)
        self.wait_sim(2.5)
        second = self.client.send_goal(self.goal(self.in_place(soles)))
        deadline = time.monotonic() + 120.0
        while second.get_comm_state() != actionlib.CommState.DONE and time.monotonic() < deadline:
            time.sleep(0.01)
        first_result, second_result = self.result_of(first), self.result_of(second)
        self.assertEqual(first.get_goal_status(), GoalStatus.PREEMPTED)
        self.assertEqual(first_result.status.code, PREEMPTED, first_result.status.message)
        self.assertIn('replaced by a new goal', first_result.status.message)
        self.assertLess(first_result.steps_completed, 6)
        self.assertEqual(second.get_goal_status(), GoalStatus.SUCCEEDED, second_result.status.message)
        self.assertEqual(second_result.status.code, OK, second_result.status.message)
        self.assertEqual(second_result.steps_completed, 2)
        rospy.loginfo('replaced: "%s"; the new goal: "%s"', first_result.status.message, second_result.status.message)
        # Cancelled while walking.
        self.current = 'cancel while walking'
        handle = self.client.send_goal(walk)
        self.wait_sim(2.0)
        self.cancel_and_wait(handle, must_be_walking=True)

    def test_4_reset_step_and_goals_after_a_reset(self):
        binary = os.path.join(self.scratch, 'binary.yaml')
        with open(binary, 'wb') as handle:
            handle.write(bytes(range(256)) * 4)
        not_a_world = os.path.join(self.scratch, 'not_a_world.yaml')
        with open(not_a_world, 'w') as handle:
            handle.write('name: [unclosed\n')
        huge = os.path.join(self.scratch, 'huge.yaml')
        with open(huge, 'wb') as handle:
            handle.truncate(17 << 20)  # sparse: larger than the 16 MiB any loader reads
        fifo = os.path.join(self.scratch, 'fifo.yaml')
        os.mkfifo(fifo)
        reset_rows = [
            ('reset a binary file (raw bytes in the message)', dict(world=binary, seed=0), INVALID),
            ('reset a file that is not a world', dict(world=not_a_world, seed=0), INVALID),
            ('reset a missing file', dict(world='/no/such/world.yaml', seed=0), NOT_FOUND),
            ('reset a directory', dict(world=self.scratch, seed=0), INVALID),
            ('reset /dev/zero', dict(world='/dev/zero', seed=0), INVALID),
            ('reset a FIFO without writer (must not block)', dict(world=fifo, seed=0), INVALID),
            ('reset a 17 MiB file', dict(world=huge, seed=0), INVALID),
            ('reset a path with NUL', dict(world='/tmp\0/x.yaml', seed=0), INVALID),
            ('reset a path of 1 MB', dict(world='/' + 'x' * 1000000, seed=0), INVALID),
        ]
        step_rows = [
            ('step: command 3', dict(command=3, steps=0), INVALID),
            ('step: command 255', dict(command=255, steps=0), INVALID),
            ('step: STEP while running', dict(command=StepSimulationRequest.STEP, steps=10), BUSY),
        ]
        for name, request, expected in reset_rows:
            before = self.joint_positions()
            self.call(name, self.reset, request, expected)
            self.assert_alive(name)
            moved = max(abs(a - b) for a, b in zip(self.joint_positions().values(), before.values()))
            self.assertLess(moved, STILL, '%s: the robot moved' % name)
        for name, request, expected in step_rows:
            self.call(name, self.step, request, expected)
            self.assert_alive(name)
        # Paused: STEP past the limit is refused, a STEP advances exactly, a cancel is still taken.
        PAUSE, RESUME, STEP = StepSimulationRequest.PAUSE, StepSimulationRequest.RESUME, StepSimulationRequest.STEP
        self.call('pause', self.step, dict(command=PAUSE, steps=0), OK)
        t0 = self.call('step 0', self.step, dict(command=STEP, steps=0), OK).sim_time.to_sec()
        self.call('step 600001', self.step, dict(command=STEP, steps=600001), INVALID)
        t1 = self.call('step 100', self.step, dict(command=STEP, steps=100), OK).sim_time.to_sec()
        self.assertAlmostEqual(t1 - t0, 0.1, places=6)
        self.call('resume', self.step, dict(command=RESUME, steps=0), OK)
        self.assert_alive('resume')

        # Goals after a reset (the clock restarts): they were RECALLED until the clock passed the old
        # goal's stamp; a cancel "at and before" a time of the old clock must not recall them either.
        soles = self.soles()
        self.walk('a goal before the reset', self.goal(self.in_place(soles)), 2)
        self.wait_sim(3.0)
        self.client.cancel_goals_at_and_before_time(rospy.Time.now())
        self.wait_sim(0.5)  # the next goal is stamped after the cancel
        before_reset = self.sim_time()
        self.assertGreater(before_reset, 5.0, 'the clock must have run for the regression to mean anything')
        walking = self.client.send_goal(self.goal(self.in_place(soles) * 5))
        self.wait_sim(1.5)
        self.call('reset while walking', self.reset, dict(world='', seed=3), OK)
        deadline = time.monotonic() + 30.0
        while walking.get_comm_state() != actionlib.CommState.DONE and time.monotonic() < deadline:
            time.sleep(0.01)
        self.current = 'the goal walking at the reset'
        result = self.result_of(walking)
        self.assertEqual(result.status.code, NOT_READY, result.status.message)
        self.assertLess(self.sim_time(), before_reset, 'the clock restarted')
        self.wait_ready()
        soles = self.soles()
        self.assertLess(self.sim_time(), before_reset)
        result = self.walk('a goal after the reset (was RECALLED)', self.goal(self.in_place(soles)), 2)
        self.assertLess(self.sim_time(), before_reset)
        rospy.loginfo('reset and step: slowest calls %s (limit %.1f s)',
                      {k: v for k, v in self.slowest.items() if k.startswith(NODE)}, CALL_LIMIT)

    def test_4a_cancel_during_a_step_call(self):
        """A ~step call blocks the node's main queue; the action has its own, served every physics step."""
        soles = self.soles()
        self.current = 'cancel during a step call'
        handle = self.client.send_goal(self.goal(self.in_place(soles) * 5))
        self.wait_sim(2.0)
        self.call('pause', self.step, dict(command=StepSimulationRequest.PAUSE, steps=0), OK)
        stepping = threading.Thread(target=lambda: self.step(command=StepSimulationRequest.STEP, steps=30000))
        stepping.start()
        time.sleep(0.3)
        self.assertTrue(stepping.is_alive(), 'the step call ended too soon for the test to mean anything')
        started = time.monotonic()
        handle.cancel()
        while handle.get_goal_status() != GoalStatus.PREEMPTING and time.monotonic() < started + 5.0:
            time.sleep(0.001)
        taken = time.monotonic() - started
        during = stepping.is_alive()
        stepping.join()
        self.call('resume', self.step, dict(command=StepSimulationRequest.RESUME, steps=0), OK)
        self.assertEqual(handle.get_goal_status() in (GoalStatus.PREEMPTING, GoalStatus.PREEMPTED), True)
        self.assertTrue(during, 'the cancel was only taken after the step call')
        self.assertLess(taken, CANCEL_LIMIT, 'the cancel was taken after %.3f s' % taken)
        rospy.loginfo('cancel during a step call: taken after %.4f s', taken)
        deadline = time.monotonic() + 60.0
        while handle.get_comm_state() != actionlib.CommState.DONE and time.monotonic() < deadline:
            time.sleep(0.005)
        self.assertEqual(self.result_of(handle).status.code, PREEMPTED)

    def test_5_topics(self):
        """stance_command and joint_references carry no status: hostile ones change nothing."""
        soles = self.soles()
        self.walk('a walk first: the robot stands at rest', self.goal(self.in_place(soles)), 2)
        (lx, ly, _, _), (rx, ry, _, _) = soles
        near = (0.5 * (lx + rx) + 0.05, 0.5 * (ly + ry), 0.0)  # 5 cm from the COG, its height kept
        rows = []
        for name, fields in (
                ('NaN COG', dict(cog=(NAN, 0.0, 0.0))), ('inf COG', dict(cog=(INF, 0.0, 0.7))),
                ('1e300 COG height', dict(cog=(0.0, 0.0, 1e300))), ('COG 2 m away', dict(cog=(2.0, 0.0, 0.0))),
                ('swing leg 7', dict(swing_leg=7)), ('zero-quaternion sole', dict(swing_leg=0, quaternion=(0, 0, 0, 0))),
                ('NaN sole', dict(swing_leg=1, sole=(NAN, 0.0, 0.0))),
                ('speed 1e300 m/s (jumped in one tick)', dict(cog=near, v=1e300)),
                ('speed 1 m/s', dict(cog=near, v=1.0)), ('speed NaN', dict(cog=near, v=NAN)),
                ('angular speed 1e300', dict(cog=near, w=1e300)), ('negative speed', dict(cog=near, v=-1.0)),
                ('unknown frame', dict(frame='nowhere')), ('frame with NUL', dict(frame='odom\0')),
        ):
            rows.append((name, fields))
        for name, fields in rows:
            self.current = 'stance_command ' + name
            before = self.joint_positions()
            message = StanceCommand()
            message.header.frame_id = fields.get('frame', 'odom')
            message.cog.x, message.cog.y, message.cog.z = fields.get('cog', (NAN, NAN, NAN))
            message.swing_leg = fields.get('swing_leg', StanceCommand.NONE)
            pose = Pose()
            pose.position.x, pose.position.y, pose.position.z = fields.get('sole', (0.0, -0.1, 0.05))
            q = fields.get('quaternion', (0.0, 0.0, 0.0, 1.0))
            pose.orientation.x, pose.orientation.y, pose.orientation.z, pose.orientation.w = q
            message.swing_sole = pose
            message.max_linear_velocity = fields.get('v', 0.0)
            message.max_angular_velocity = fields.get('w', 0.0)
            self.stance.publish(message)
            self.wait_sim(0.5)
            moved = max(abs(a - b) for a, b in zip(self.joint_positions().values(), before.values()))
            self.assertLess(moved, STILL, '%s: the robot moved (%.3f rad)' % (self.current, moved))
            self.assert_alive(self.current)
        for name, names, positions in (('unknown joint', ['no_joint'], [0.0]), ('NaN', ['l_knee_joint'], [NAN]),
                                       ('names and positions differ', ['l_knee_joint'], [])):
            self.current = 'joint_references ' + name
            message = JointState()
            message.name, message.position = names, positions
            self.references.publish(message)
            self.wait_sim(0.3)
            self.assert_alive(self.current)
        # The controller still walks.
        self.walk('a goal after the hostile topics', self.goal(self.in_place(self.soles())), 2)

    def test_6_randomised_goals(self):
        """Valid in-place walks, half of them with one field made hostile: each is walked or refused."""
        calls = rospy.get_param('~random_goals', 6)
        generator = random.Random(rospy.get_param('~seed', 1))
        pick = generator.choice
        hostile_numbers = [NAN, INF, -INF, -1.0, 1e300, -1e300, 1e-300, 0.26, 1.0, 10.001, 11.0]
        mutations = [
            lambda g: setattr(g, 'step_time', pick(hostile_numbers)),
            lambda g: setattr(g, 'double_support_ratio', pick(hostile_numbers)),
            lambda g: setattr(g, 'swing_height', pick(hostile_numbers)),
            lambda g: setattr(g.footsteps.header, 'frame_id', pick(['nowhere', 'odom\0', 'x' * 1000])),
            lambda g: setattr(pick(g.footsteps.footsteps), 'leg', pick([2, 7, 255])),
            lambda g: setattr(pick(g.footsteps.footsteps), 'step_time', pick(hostile_numbers)),
            lambda g: setattr(pick(g.footsteps.footsteps), 'swing_height', pick(hostile_numbers)),
            lambda g: setattr(pick(g.footsteps.footsteps).pose.position, pick('xyz'),
                              pick(hostile_numbers + [0.5, -0.5])),
            lambda g: setattr(pick(g.footsteps.footsteps).pose.orientation, pick('xyzw'), pick(hostile_numbers + [0.0])),
            lambda g: g.footsteps.footsteps.reverse(),
            lambda g: g.footsteps.footsteps.clear(),
        ]
        started = time.monotonic()
        walked = 0
        for i in range(calls):
            soles = self.soles()
            goal = self.goal(self.in_place(soles) * pick([1, 1, 2]), frame=pick(['odom', 'odom', 'map', '']),
                             step_time=pick([0.0, 0.0, 0.8, 1.2]), double_support_ratio=pick([0.0, 0.0, 0.3]),
                             swing_height=pick([0.0, 0.0, 0.03, 0.08]))
            mutated = generator.random() < 0.5
            if mutated:
                pick(mutations)(goal)
            self.current = 'random goal %d (%s)' % (i, 'mutated' if mutated else 'valid')
            handle, elapsed = self.send(goal)
            result = self.result_of(handle)
            self.assertNotEqual(result.status.code, FELL, '%s: the robot fell' % self.current)
            if not mutated:
                self.assertEqual(result.status.code, OK, '%s: %s' % (self.current, result.status.message))
            walked += result.steps_completed > 0
            if result.status.code != OK:
                self.assertTrue(result.status.message, self.current)
                if result.steps_completed == 0:
                    self.assertLess(elapsed, REFUSE_LIMIT, '%s: refused after %.3f s' % (self.current, elapsed))
            self.assert_alive(self.current)
        rospy.loginfo('randomised goals: %d in %.1f s, %d walked', calls, time.monotonic() - started, walked)


if __name__ == '__main__':
    rostest.rosrun('safe_locomotion', 'hostile_chidori_sim', TestHostileChidoriSim)
