#!/usr/bin/env python3
"""rostest: hostile requests to footstep_planner (service and action plan_footsteps) and hostile
messages to material_segmentation (images, camera_info) and semantic_mapping (clouds), which have no
service or action: their inputs are their interface (test/ros/hostile_perception_planning.test).

After every request or message: the node is alive and answering; a refused plan request published
nothing (the latched ~footsteps topic was not republished); a dropped frame or cloud published
nothing (no label image, an unchanged terrain cloud); and a plan request was answered within its
limit (docs/planner.md: its time limit, plus two tf waits, plus PLAN_MARGIN). A cancelled action plan
ends PREEMPTED within CANCEL_LIMIT of wall time.

~random_requests randomised plan requests follow (a few in scripts/test, more in scripts/soak --fuzz).
"""
import math
import random
import struct
import threading
import time
import unittest

import actionlib
import rosnode
import rospy
import rostest
from actionlib_msgs.msg import GoalStatus
from sensor_msgs.msg import CameraInfo, Image, PointCloud2, PointField

from safe_locomotion.msg import Footstep, FootstepArray, PlanFootstepsAction, PlanFootstepsGoal, Status
from safe_locomotion.srv import PlanFootsteps, PlanFootstepsRequest

PLANNER = '/footstep_planner'
SEGMENTATION = '/material_segmentation'
MAPPING = '/semantic_mapping'
DEFAULT_TIME_LIMIT = 1.0  # config/footstep_planner.yaml [s]
TF_TIMEOUT = 0.2          # the planner's ~tf_timeout [s]
PLAN_MARGIN = 1.0         # [s] beyond the time limit and the tf waits (transport, map version)
CANCEL_LIMIT = 0.1        # [s] wall time from a cancel to the PREEMPTED result
QUIET = 0.5               # [s] wall time a dropped input is watched for an output
NAN, INF = math.nan, math.inf

OK = Status.OK
INVALID = Status.INVALID_ARGUMENT
UNKNOWN_FRAME = Status.UNKNOWN_FRAME
PLANNED = {Status.OK, Status.PARTIAL_PLAN}
# Codes plan_footsteps may answer with (srv/PlanFootsteps.srv, docs/planner.md).
DOCUMENTED = {OK, INVALID, UNKNOWN_FRAME, Status.EMPTY_MAP, Status.START_OFF_MAP, Status.START_UNSUPPORTED,
              Status.GOAL_OFF_MAP, Status.GOAL_IN_OBSTACLE, Status.NO_PATH, Status.PARTIAL_PLAN, Status.TIMEOUT,
              Status.PREEMPTED, Status.INTERNAL_ERROR}


class Counter:
    """Counts the messages of a topic and keeps the latest."""

    def __init__(self, topic, kind):
        self.lock = threading.Lock()
        self.count = 0
        self.latest = None
        self.subscriber = rospy.Subscriber(topic, kind, self._received, queue_size=10)

    def _received(self, message):
        with self.lock:
            self.count += 1
            self.latest = message

    def state(self):
        with self.lock:
            return self.count, self.latest


def foot(leg, x, y, yaw=0.0, quaternion=None):
    f = Footstep()
    f.leg = leg
    f.pose.position.x, f.pose.position.y = x, y
    q = quaternion if quaternion is not None else (0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2))
    f.pose.orientation.x, f.pose.orientation.y, f.pose.orientation.z, f.pose.orientation.w = q
    return f


def request(goal=(2.5, 0.0), goal_quaternion=(0, 0, 0, 1), goal_frame='map', feet=None, start_frame='map',
            use_current_start=False, time_limit=0.0, max_expansions=0, max_steps=0):
    r = PlanFootstepsRequest()
    r.use_current_start = use_current_start
    r.start.header.frame_id = start_frame
    r.start.footsteps = feet if feet is not None else [foot(Footstep.LEFT, 0.0, 0.1), foot(Footstep.RIGHT, 0.0, -0.1)]
    r.goal.header.frame_id = goal_frame
    r.goal.pose.position.x, r.goal.pose.position.y = goal
    (r.goal.pose.orientation.x, r.goal.pose.orientation.y, r.goal.pose.orientation.z,
     r.goal.pose.orientation.w) = goal_quaternion
    r.time_limit, r.max_expansions, r.max_steps = time_limit, max_expansions, max_steps
    return r


def printable(text):
    return '\ufffd' not in text and not any(ord(c) < 0x20 or ord(c) == 0x7f for c in text)


def image(width, height, encoding, step=None, data=None, stamp=None, frame='camera_down_rgb_optical_frame'):
    m = Image()
    m.header.stamp = stamp or rospy.Time.now()
    m.header.frame_id = frame
    m.width, m.height, m.encoding = width, height, encoding
    bytes_per_pixel = {'rgb8': 3, 'bgr8': 3, '32FC1': 4, '16UC1': 2, 'mono8': 1}.get(encoding, 1)
    m.step = step if step is not None else width * bytes_per_pixel
    if data is None:
        if encoding == '32FC1':
            data = struct.pack('<f', 1.0) * (width * height)
        else:
            data = bytes([120]) * (m.step * height)
    m.data = data
    return m


def cloud(points, fields=None, point_step=16, width=None, height=1, row_step=None, data=None, frame='map'):
    m = PointCloud2()
    m.header.frame_id = frame
    m.header.stamp = rospy.Time(0)
    m.fields = fields if fields is not None else [
        PointField('x', 0, PointField.FLOAT32, 1), PointField('y', 4, PointField.FLOAT32, 1),
        PointField('z', 8, PointField.FLOAT32, 1), PointField('label', 12, PointField.UINT32, 1)]
    m.point_step = point_step
    m.width = width if width is not None else len(points)
    m.height = height
    m.row_step = row_step if row_step is not None else m.width * point_step
    m.is_dense = False
    m.data = data if data is not None else b''.join(struct.pack('<fffI', *p) for p in points)
    return m


class TestHostilePerceptionPlanning(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('test_hostile_perception_planning')
        rospy.wait_for_service(PLANNER + '/plan_footsteps', 60.0)
        cls.plan = rospy.ServiceProxy(PLANNER + '/plan_footsteps', PlanFootsteps)
        cls.action = actionlib.SimpleActionClient(PLANNER + '/plan_footsteps', PlanFootstepsAction)
        assert cls.action.wait_for_server(rospy.Duration(30.0)), 'no plan_footsteps action'
        cls.footsteps = Counter(PLANNER + '/footsteps', FootstepArray)
        cls.slowest = (0.0, '')
        time.sleep(1.0)  # actionlib's connection race

    # ---- footstep_planner ----

    def plan_rows(self):
        L, R = Footstep.LEFT, Footstep.RIGHT
        rows = []
        for value in (NAN, INF, -INF):
            rows.append(('goal x = %r' % value, request(goal=(value, 0.0)), INVALID))
            rows.append(('start foot y = %r' % value, request(feet=[foot(L, 0.0, value), foot(R, 0.0, -0.1)]), INVALID))
        for q, what in (((0, 0, 0, 0), 'zero'), ((NAN, 0, 0, 1), 'NaN'), ((INF, 0, 0, 1), 'inf')):
            rows.append(('goal quaternion %s' % what, request(goal_quaternion=q), INVALID))
            rows.append(('start quaternion %s' % what, request(feet=[foot(L, 0, 0.1, quaternion=q), foot(R, 0, -0.1)]),
                         INVALID))
        for value in (NAN, INF, -1.0, -1e-9, 60.001, 1e300):
            rows.append(('time_limit %r' % value, request(time_limit=value), INVALID))
        for value in (65536, 2 ** 32 - 1):
            rows.append(('max_steps %d' % value, request(max_steps=value), INVALID))
        rows += [
            ('goal frame empty', request(goal_frame=''), INVALID),
            ('goal frame unknown', request(goal_frame='nowhere'), UNKNOWN_FRAME),
            ('goal frame with NUL', request(goal_frame='map\0odom'), UNKNOWN_FRAME),
            ('goal frame of 100 kB', request(goal_frame='f' * 100000), UNKNOWN_FRAME),
            ('start frame empty', request(start_frame=''), INVALID),
            ('start frame unknown', request(start_frame='nowhere'), UNKNOWN_FRAME),
            ('use_current_start without sole frames in tf', request(use_current_start=True), UNKNOWN_FRAME),
            ('no start feet', request(feet=[]), INVALID),
            ('one start foot', request(feet=[foot(L, 0, 0.1)]), INVALID),
            ('three start feet', request(feet=[foot(L, 0, 0.1), foot(R, 0, -0.1), foot(L, 0, 0.3)]), INVALID),
            ('two left feet', request(feet=[foot(L, 0, 0.1), foot(L, 0, -0.1)]), INVALID),
            ('leg 7', request(feet=[foot(7, 0, 0.1), foot(R, 0, -0.1)]), INVALID),
            ('10^5 start feet', request(feet=[foot(L, 0, 0.1), foot(R, 0, -0.1)] * 50000), INVALID),
            ('goal 1e300 m away', request(goal=(1e300, 0.0)), Status.GOAL_OFF_MAP),
            ('start 1e300 m away', request(feet=[foot(L, 1e300, 0.1), foot(R, 1e300, -0.1)]), Status.START_OFF_MAP),
        ]
        return rows

    def plan_limit(self, r):
        # A time limit out of range is refused at once: the default bounds that call too.
        limit = r.time_limit if 0.0 < r.time_limit <= 60.0 else DEFAULT_TIME_LIMIT
        return limit + 2 * TF_TIMEOUT + PLAN_MARGIN

    def check_plan(self, name, r, expected, via_action=False):
        count_before, _ = self.footsteps.state()
        started = time.monotonic()
        if via_action:
            goal = PlanFootstepsGoal(use_current_start=r.use_current_start, start=r.start, goal=r.goal,
                                     time_limit=r.time_limit, max_expansions=r.max_expansions, max_steps=r.max_steps)
            self.action.send_goal(goal)
            self.assertTrue(self.action.wait_for_result(rospy.Duration(self.plan_limit(r) * 5)), '%s: no result' % name)
            response = self.action.get_result()
        else:
            try:
                response = self.plan(r)
            except rospy.ServiceException as error:
                self.fail('%s: the service failed instead of answering with a status: %s' % (name, error))
        elapsed = time.monotonic() - started
        if elapsed > self.slowest[0]:
            type(self).slowest = (elapsed, name)
        code = response.status.code
        self.assertIn(code, DOCUMENTED, '%s: undocumented code %d' % (name, code))
        self.assertTrue(printable(response.status.message), '%s: %r' % (name, response.status.message))
        if expected is not None:
            self.assertEqual(code, expected, '%s: %s' % (name, response.status.message))
        self.assertLess(elapsed, self.plan_limit(r), '%s: answered after %.3f s' % (name, elapsed))
        self.assertTrue(rosnode.rosnode_ping(PLANNER, max_count=1), '%s: footstep_planner died' % name)
        if code not in PLANNED and code not in (Status.NO_PATH, Status.TIMEOUT, Status.PREEMPTED):
            self.assertTrue(response.status.message, '%s: refused without a message' % name)
            time.sleep(0.05)
            self.assertEqual(self.footsteps.state()[0], count_before, '%s: a refused request published a plan' % name)
        return response

    def test_1_plan_footsteps_table(self):
        response = self.check_plan('a valid plan first', request(), None)
        self.assertIn(response.status.code, PLANNED, response.status.message)
        rows = self.plan_rows()
        started = time.monotonic()
        for name, r, expected in rows:
            self.check_plan('service: ' + name, r, expected)
        for name, r, expected in rows:
            if '10^5' in name or '100 kB' in name:
                continue  # the service rows cover the big ones; the action shares the handler
            self.check_plan('action: ' + name, r, expected, via_action=True)
        rospy.loginfo('plan_footsteps table: %d rows twice in %.1f s, slowest %.3f s (%s)', len(rows),
                      time.monotonic() - started, self.slowest[0], self.slowest[1])
        response = self.check_plan('a valid plan after the table', request(), None)
        self.assertIn(response.status.code, PLANNED, response.status.message)

    def test_2_cancel_a_plan(self):
        """A cold far-goal plan (a new goal each try) is cancelled: PREEMPTED within CANCEL_LIMIT."""
        taken = None
        for goal in ((2.5, 1.2), (2.8, -1.2), (2.2, 1.4), (2.6, -0.8), (2.9, 0.5), (2.4, -1.4), (2.7, 1.0)):
            r = request(goal=goal, time_limit=30.0)
            self.action.send_goal(PlanFootstepsGoal(start=r.start, goal=r.goal, time_limit=30.0))
            deadline = time.monotonic() + 5.0
            while self.action.get_state() == GoalStatus.PENDING and time.monotonic() < deadline:
                time.sleep(0.001)
            if self.action.get_state() != GoalStatus.ACTIVE:
                continue  # done before the cancel: too fast to cancel, try another goal
            started = time.monotonic()
            self.action.cancel_goal()
            self.assertTrue(self.action.wait_for_result(rospy.Duration(10.0)))
            elapsed = time.monotonic() - started
            if self.action.get_state() != GoalStatus.PREEMPTED:
                continue  # it finished between the check and the cancel
            self.assertEqual(self.action.get_result().status.code, Status.PREEMPTED)
            taken = elapsed
            break
        self.assertIsNotNone(taken, 'no plan lasted long enough to be cancelled')
        rospy.loginfo('plan cancelled: PREEMPTED %.4f s after the cancel (limit %.1f s)', taken, CANCEL_LIMIT)
        self.assertLess(taken, CANCEL_LIMIT)
        self.assertTrue(rosnode.rosnode_ping(PLANNER, max_count=1))

    def test_3_randomised_plan_requests(self):
        calls = rospy.get_param('~random_requests', 20)
        generator = random.Random(rospy.get_param('~seed', 1))
        pick = generator.choice
        numbers = [0.0, 0.1, -0.1, 1.0, 2.5, -3.0, 1e300, NAN, INF]
        frames = ['map', 'map', 'map', '', 'nowhere', 'map\0']
        quaternions = [(0, 0, 0, 1)] * 4 + [(0, 0, 0.7071068, 0.7071068), (0, 0, 0, 0), (NAN, 0, 0, 1)]
        started = time.monotonic()
        for i in range(calls):
            feet = [foot(pick([0, 1, 0, 1, 5]), pick(numbers), pick(numbers), quaternion=pick(quaternions))
                    for _ in range(pick([2, 2, 2, 1, 3]))]
            r = request(goal=(pick(numbers), pick(numbers)), goal_quaternion=pick(quaternions), goal_frame=pick(frames),
                        feet=pick([None, None, feet]), start_frame=pick(frames),
                        time_limit=pick([0.0, 0.0, 0.2, 1.0, -1.0, NAN, 61.0]),
                        max_expansions=pick([0, 0, 1, 100, 2 ** 32 - 1]), max_steps=pick([0, 0, 1, 5, 65535, 65536]))
            self.check_plan('random request %d' % i, r, None, via_action=generator.random() < 0.3)
        rospy.loginfo('randomised plan requests: %d in %.1f s', calls, time.monotonic() - started)

    # ---- material_segmentation ----

    def test_4_material_segmentation_inputs(self):
        labels = Counter(SEGMENTATION + '/label', Image)  # a subscriber: the node takes its inputs now
        clouds = Counter(SEGMENTATION + '/cloud', PointCloud2)  # never: the camera_info below is NaN
        rgb_pub = rospy.Publisher('/camera_down/rgb/image_raw', Image, queue_size=5)
        depth_pub = rospy.Publisher('/camera_down/depth/image_raw', Image, queue_size=5)
        info_pub = rospy.Publisher('/camera_down/rgb/camera_info', CameraInfo, queue_size=5, latch=True)
        deadline = time.monotonic() + 20.0
        while (rgb_pub.get_num_connections() == 0 or depth_pub.get_num_connections() == 0) and \
                time.monotonic() < deadline:
            time.sleep(0.05)
        self.assertGreater(rgb_pub.get_num_connections(), 0, 'material_segmentation did not subscribe')
        info = CameraInfo()
        info.width, info.height = 320, 256
        info.K = [NAN, 0, 160, 0, NAN, 128, 0, 0, 1]
        info_pub.publish(info)

        def frame_pair(rgb, depth):
            stamp = rospy.Time.now()
            rgb.header.stamp = depth.header.stamp = stamp
            rgb_pub.publish(rgb)
            depth_pub.publish(depth)

        def valid():
            return image(320, 256, 'rgb8'), image(320, 256, '32FC1')

        # A valid frame is segmented (so the test can see an output at all).
        before = labels.state()[0]
        deadline = time.monotonic() + 30.0
        while labels.state()[0] == before and time.monotonic() < deadline:
            frame_pair(*valid())
            time.sleep(0.3)
        self.assertGreater(labels.state()[0], before, 'a valid frame gave no label image')
        rows = [
            ('rgb data shorter than step x height', image(320, 256, 'rgb8', data=b'\x01' * 10), image(320, 256, '32FC1')),
            ('depth data empty', image(320, 256, 'rgb8'), image(320, 256, '32FC1', data=b'')),
            ('rgb claims 100000 x 100000', image(100000, 100000, 'rgb8', data=b'\x01' * 30), image(320, 256, '32FC1')),
            ('rgb 0 x 0', image(0, 0, 'rgb8', data=b''), image(0, 0, '32FC1', data=b'')),
            ('rgb step shorter than a row', image(320, 256, 'rgb8', step=10), image(320, 256, '32FC1')),
            ('unknown encoding', image(320, 256, 'no_such_encoding', step=960), image(320, 256, '32FC1')),
            ('rgb as 16UC1', image(320, 256, '16UC1'), image(320, 256, '32FC1')),
            ('depth as rgb8', image(320, 256, 'rgb8'), image(320, 256, 'rgb8')),
            ('sizes differ', image(320, 256, 'rgb8'), image(160, 128, '32FC1')),
            ('rgb 5000 x 1 (over the side limit)', image(5000, 1, 'rgb8'), image(5000, 1, '32FC1')),
        ]
        for name, rgb, depth in rows:
            time.sleep(0.2)  # the previous valid frame's outputs have arrived
            before = labels.state()[0]
            frame_pair(rgb, depth)
            time.sleep(QUIET)
            self.assertTrue(rosnode.rosnode_ping(SEGMENTATION, max_count=1), '%s: material_segmentation died' % name)
            self.assertEqual(labels.state()[0], before, '%s: a dropped frame published a label image' % name)
        # Still working.
        before = labels.state()[0]
        deadline = time.monotonic() + 20.0
        while labels.state()[0] == before and time.monotonic() < deadline:
            frame_pair(*valid())
            time.sleep(0.3)
        self.assertGreater(labels.state()[0], before, 'no label image after the hostile frames')
        self.assertEqual(clouds.state()[0], 0, 'a cloud from a camera_info with NaN intrinsics')

    # ---- semantic_mapping ----

    def test_5_semantic_mapping_clouds(self):
        terrain = Counter(MAPPING + '/terrain_cloud', PointCloud2)
        pub = rospy.Publisher('/hostile_cloud', PointCloud2, queue_size=10)
        deadline = time.monotonic() + 20.0
        while pub.get_num_connections() == 0 and time.monotonic() < deadline:
            time.sleep(0.05)
        self.assertGreater(pub.get_num_connections(), 0, 'semantic_mapping did not subscribe')
        good = [(x * 0.02, y * 0.02, 0.0, 0) for x in range(20) for y in range(20)]
        rows = [
            ('data shorter than width x point_step', cloud(good, data=b'\x00' * 16)),
            ('width 10^8 with no data', cloud([], width=10 ** 8, data=b'')),
            ('data longer than row_step x height', cloud(good, data=b'\x00' * (16 * 400 + 4096))),
            ('row_step shorter than a row', cloud(good, row_step=4)),
            ('no z field', cloud(good, fields=[PointField('x', 0, PointField.FLOAT32, 1),
                                               PointField('y', 4, PointField.FLOAT32, 1)])),
            ('x as float64', cloud(good, fields=[PointField('x', 0, PointField.FLOAT64, 1),
                                                 PointField('y', 8, PointField.FLOAT32, 1),
                                                 PointField('z', 12, PointField.FLOAT32, 1)])),
            ('field beyond the point', cloud(good, fields=[PointField('x', 0, PointField.FLOAT32, 1),
                                                           PointField('y', 4, PointField.FLOAT32, 1),
                                                           PointField('z', 100, PointField.FLOAT32, 1)])),
            ('unknown datatype', cloud(good, fields=[PointField('x', 0, 99, 1), PointField('y', 4, PointField.FLOAT32, 1),
                                                     PointField('z', 8, PointField.FLOAT32, 1)])),
            ('unknown frame', cloud(good, frame='nowhere')),
        ]
        for name, message in rows:
            pub.publish(message)
            time.sleep(QUIET)
            self.assertTrue(rosnode.rosnode_ping(MAPPING, max_count=1), '%s: semantic_mapping died' % name)
            self.assertEqual(terrain.state()[0], 0, '%s: a dropped cloud made a terrain cloud' % name)
        # A valid cloud makes one; later hostile ones leave it as it is.
        deadline = time.monotonic() + 10.0
        while terrain.state()[0] == 0 and time.monotonic() < deadline:
            pub.publish(cloud(good))
            time.sleep(0.6)
        count, latest = terrain.state()
        self.assertGreater(count, 0, 'a valid cloud made no terrain cloud')
        time.sleep(1.2)
        reference = terrain.state()[1].data
        # Points the map drops one by one (it counts the cloud, so this row comes after the first terrain).
        rows.append(('NaN and inf points, a label out of range',
                     cloud([(NAN, 0, 0, 0), (INF, 0, 0, 0), (0, 0, -INF, 0), (0.1, 0.1, 0.0, 10 ** 6)])))
        for name, message in rows:
            pub.publish(message)
            time.sleep(0.2)
        time.sleep(1.2)
        self.assertTrue(rosnode.rosnode_ping(MAPPING, max_count=1))
        self.assertEqual(terrain.state()[1].data, reference, 'hostile clouds changed the terrain cloud')


if __name__ == '__main__':
    rostest.rosrun('safe_locomotion', 'hostile_perception_planning', TestHostilePerceptionPlanning)
