#!/usr/bin/env python3
"""rostest: hostile requests to every service of safety_cost_db, each with its expected status code.

After every call: the node is alive and answering, a refused request left the stored table, the
stored trials and the latched table topic as they were, and the call took no longer than the
documented limit (docs/safety_cost_database.md, "Time limit": 1 s).

Then ~random_calls requests (25 in scripts/test, thousands in scripts/soak --db-fuzz) are drawn at
random (seed ~seed) from the same hostile and valid values; their status is not known in advance,
so each is held to the invariants: a documented code, a message when refused, nothing changed when
refused, within the limit, node alive.
"""
import collections
import math
import os
import random
import stat
import sys
import tempfile
import threading
import time
import unittest

import rosnode
import rospy
import rostest
from geometry_msgs.msg import PoseStamped

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from db_test_support import DbClient  # noqa: E402

from safe_locomotion.msg import MaterialCostArray, Status  # noqa: E402
from safe_locomotion.srv import SetMaterialCostRequest  # noqa: E402

NODE = '/safety_cost_db'
CALL_LIMIT = 1.0       # [s] documented limit of one call
PUBLISH_WAIT = 0.1     # [s] how long a refused call is watched for a table message
NAN, INF = math.nan, math.inf
HOSTILE_NUMBERS = [NAN, INF, -INF, 1e300, -1e300, 1e-300, -1e-300, 1e-320, 1e308, -1.0]
HUGE = 'x' * 1000000   # 1 MB string

OK = Status.OK
INVALID = Status.INVALID_ARGUMENT
NOT_FOUND = Status.NOT_FOUND
STORAGE = Status.STORAGE_ERROR
CONFIRM = Status.CONFIRMATION_REQUIRED

# Status codes each service may answer with (the srv comments).
DOCUMENTED = {
    'get': {OK, INVALID, STORAGE},
    'set': {OK, INVALID, STORAGE},
    'list': {OK, INVALID, STORAGE},
    'record_trial': {OK, INVALID, STORAGE},
    'reset': {OK, INVALID, CONFIRM, NOT_FOUND, STORAGE},
    'export': {OK, INVALID, STORAGE},
    'import': {OK, INVALID, NOT_FOUND, STORAGE},
}

# What a row may do to the database: refused and read-only calls change nothing and publish
# nothing; a write may change the table and publish it.
REFUSED, READ, WRITE = 'refused', 'read', 'write'


def pose(frame='map', position=(1.0, 0.5, 0.02), orientation=(0.0, 0.0, 0.0, 1.0)):
    message = PoseStamped()
    message.header.frame_id = frame
    message.pose.position.x, message.pose.position.y, message.pose.position.z = position
    (message.pose.orientation.x, message.pose.orientation.y, message.pose.orientation.z,
     message.pose.orientation.w) = orientation
    return message


def trial(label='sponge', delta_force=18.1, delta_position=2.24e-3, stiffness=0.0, source='fuzz', **pose_args):
    return dict(label=label, foothold=pose(**pose_args), delta_force=delta_force,
                delta_position=delta_position, stiffness=stiffness, source=source)


def setting(label='sponge', mode=SetMaterialCostRequest.BY_COST, safety_cost=1.0, stiffness=1e4):
    return dict(label=label, mode=mode, safety_cost=safety_cost, stiffness=stiffness)


def export_text(label='"sponge"', delta_force='18.1', delta_position='0.00224', stiffness='8080.357142857143'):
    """An export in the documented format with one trial whose fields are given as YAML text."""
    return ('format: safe_locomotion/safety_cost_database\nschema_version: 1\nexported_at: 1700000100\n'
            'parameters: {weight: 5, stiffness_offset: 45000}\nmaterials:\n'
            '  - label: %s\n    manual_cost: ~\n    first_update: 1700000000\n    last_update: 1700000000\n'
            '    combined: {safety_cost: 8.586, stiffness: 8080.36, stiffness_spread: 0, trial_count: 1, manual: false}\n'
            '    trials:\n      - {id: 1, stamp: 1700000000, frame_id: map, position: [0, 0, 0], '
            'orientation: [0, 0, 0, 1], delta_force: %s, delta_position: %s, stiffness: %s, '
            'safety_cost: 8.586, source: fuzz}\n' % (label, delta_force, delta_position, stiffness))


class LatchedTable:
    """Counts the table messages and keeps the latest one."""

    def __init__(self):
        self.lock = threading.Lock()
        self.count = 0
        self.latest = None
        self.subscriber = rospy.Subscriber(NODE + '/table', MaterialCostArray, self._received)

    def _received(self, message):
        with self.lock:
            self.count += 1
            self.latest = message

    def state(self):
        with self.lock:
            return self.count, self.latest


def table_key(table):
    """The stored content of a MaterialCostArray, without its stamp."""
    return (table.weight, table.stiffness_offset,
            tuple((m.label, m.known, m.safety_cost, m.stiffness, m.stiffness_spread, m.trial_count, m.manual,
                   m.first_update, m.last_update) for m in table.materials))


def trials_key(trials):
    return tuple((t.id, t.label, t.foothold.header.frame_id, t.delta_force, t.delta_position, t.stiffness,
                  t.safety_cost, t.source) for t in trials)


class TestSafetyCostDbFuzz(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('test_safety_cost_db_fuzz')
        cls.db = DbClient(NODE)
        cls.latched = LatchedTable()
        cls.scratch = tempfile.mkdtemp(prefix='db_fuzz_', dir=rospy.get_param('~scratch_dir', '/tmp'))
        cls.slowest = (0.0, '')
        cls.calls = 0

    # ---- helpers ----

    def scratch_file(self, name, text=None, mode=None):
        path = os.path.join(self.scratch, name)
        if text is not None:
            with open(path, 'w') as handle:
                handle.write(text)
        if mode is not None:
            os.chmod(path, mode)
        return path

    def stored(self):
        """The table and every trial, as the node answers them (and checks that it answers)."""
        started = time.monotonic()
        response = self.db.list(include_trials=True, label='')
        self.assertLess(time.monotonic() - started, CALL_LIMIT, 'list took longer than the limit')
        self.assertEqual(response.status.code, OK, response.status.message)
        return table_key(response.table), trials_key(response.trials)

    def wait_for_latched(self, expected_table):
        deadline = time.monotonic() + 5.0
        while time.monotonic() < deadline:
            _, latest = self.latched.state()
            if latest is not None and table_key(latest) == expected_table:
                return
            time.sleep(0.01)
        self.fail('the latched table does not show the stored table')

    def call(self, service, request, name):
        """Calls one service with a dict of request fields; returns the response and checks the limit."""
        proxy = {'get': self.db.get, 'set': self.db.set, 'list': self.db.list, 'record_trial': self.db.record_trial,
                 'reset': self.db.reset, 'export': self.db.export, 'import': self.db.import_}[service]
        started = time.monotonic()
        try:
            response = proxy(**request)
        except rospy.ServiceException as error:
            self.fail('%s: %s failed instead of answering with a status: %s' % (name, service, error))
        elapsed = time.monotonic() - started
        self.calls += 1
        if elapsed > self.slowest[0]:
            type(self).slowest = (elapsed, name)
        self.assertLess(elapsed, CALL_LIMIT, '%s: %s took %.3f s' % (name, service, elapsed))
        return response

    def check(self, service, request, expected, effect, name):
        """One row: the expected code (None = any documented one) and the invariants after it."""
        before = self.stored()
        count_before, _ = self.latched.state()
        response = self.call(service, request, name)
        code = response.status.code
        self.assertIn(code, DOCUMENTED[service], '%s: undocumented code %d (%s)' % (name, code, response.status.message))
        if expected is not None:
            self.assertEqual(code, expected, '%s: %s' % (name, response.status.message))
        if code != OK:
            self.assertTrue(response.status.message, '%s: refused without a message' % name)
            effect = REFUSED
        self.assertTrue(rosnode.rosnode_ping(NODE, max_count=1), '%s: the node died' % name)
        after = self.stored()
        if effect in (REFUSED, READ):
            self.assertEqual(after, before, '%s: the stored table changed' % name)
            time.sleep(PUBLISH_WAIT)
            count_after, latest = self.latched.state()
            self.assertEqual(count_after, count_before, '%s: the latched table was republished' % name)
            self.assertEqual(table_key(latest), before[0], '%s: the latched table differs from the stored one' % name)
        else:
            self.wait_for_latched(after[0])
        return response

    def run_table(self, rows):
        for name, service, request, expected, effect in rows:
            self.check(service, request, expected, effect, name)

    # ---- the table ----

    def rows(self):
        readonly_dir = os.path.join(self.scratch, 'readonly_dir')
        os.mkdir(readonly_dir)
        os.chmod(readonly_dir, 0o555)
        readonly_file = self.scratch_file('readonly.yaml', 'precious\n', 0o444)
        fifo = os.path.join(self.scratch, 'pipe.yaml')
        os.mkfifo(fifo)
        not_yaml = self.scratch_file('not_yaml.yaml', 'this: is: not: [valid yaml\n')
        good_export = os.path.join(self.scratch, 'good_export.yaml')
        rows = []

        # record_trial: every numeric field with every hostile number.
        for field in ('delta_force', 'delta_position'):
            for value in HOSTILE_NUMBERS + [0.0]:
                rows.append(('record_trial %s=%r' % (field, value), 'record_trial', trial(**{field: value}),
                             INVALID, REFUSED))
        for value in HOSTILE_NUMBERS:
            rows.append(('record_trial stiffness=%r' % value, 'record_trial', trial(stiffness=value), INVALID, REFUSED))
        rows += [
            ('record_trial denormal dF over 1 m (was c_s = inf)', 'record_trial',
             trial(delta_force=1e-320, delta_position=1.0), INVALID, REFUSED),
            ('record_trial 1e308 N over 1e-308 m (was an exception)', 'record_trial',
             trial(delta_force=1e308, delta_position=1e-308), INVALID, REFUSED),
            ('record_trial dF/dP = 1e12 N/m', 'record_trial', trial(delta_force=1e6, delta_position=1e-6),
             INVALID, REFUSED),
        ]
        for axis in range(3):
            for value in (NAN, INF, 1e300):
                position = [1.0, 0.5, 0.02]
                position[axis] = value
                rows.append(('record_trial position[%d]=%r' % (axis, value), 'record_trial',
                             trial(position=tuple(position)), INVALID, REFUSED))
        for orientation, what in (((0, 0, 0, 0), 'zero (was stored as identity)'), ((NAN, 0, 0, 1), 'NaN'),
                                  ((0, 0, 0, 2), 'norm 2'), ((1e300, 0, 0, 1), '1e300'), ((INF, 0, 0, 0), 'inf')):
            rows.append(('record_trial quaternion %s' % what, 'record_trial', trial(orientation=orientation),
                         INVALID, REFUSED))
        for label, what in (('', 'empty'), ('\0sponge', 'leading NUL (was a raw SQL error)'),
                            ('spo\0nge', 'embedded NUL (was stored)'), ('a\nb', 'newline'), (HUGE, '1 MB')):
            rows.append(('record_trial label %s' % what, 'record_trial', trial(label=label), INVALID, REFUSED))
        rows += [
            ('record_trial frame with NUL', 'record_trial', trial(frame='map\0odom'), INVALID, REFUSED),
            ('record_trial frame of 1 MB', 'record_trial', trial(frame=HUGE), INVALID, REFUSED),
            ('record_trial source with NUL', 'record_trial', trial(source='\0'), INVALID, REFUSED),
            ('record_trial source of 1 MB', 'record_trial', trial(source=HUGE), INVALID, REFUSED),
            # Accepted: the database stores the frame as given (it has no tf), and the range ends.
            ('record_trial unknown frame is stored as given', 'record_trial', trial(frame='no_such_frame'), OK, WRITE),
            ('record_trial empty frame', 'record_trial', trial(label='board', frame=''), OK, WRITE),
            ('record_trial smallest dF and dP', 'record_trial',
             trial(label='board', delta_force=1e-3, delta_position=1e-6), OK, WRITE),
            ('record_trial largest dF and dP', 'record_trial',
             trial(label='board', delta_force=1e6, delta_position=1.0), OK, WRITE),
        ]

        # set
        for value in HOSTILE_NUMBERS:
            expected = OK if 0.0 <= value <= 1e6 else INVALID  # a tiny positive cost is a valid cost
            rows.append(('set BY_COST safety_cost=%r' % value, 'set', setting(safety_cost=value), expected,
                         WRITE if expected == OK else REFUSED))
        for value in HOSTILE_NUMBERS + [0.0]:
            rows.append(('set BY_STIFFNESS stiffness=%r' % value, 'set',
                         setting(mode=SetMaterialCostRequest.BY_STIFFNESS, stiffness=value), INVALID, REFUSED))
        rows += [
            ('set mode 2', 'set', setting(mode=2), INVALID, REFUSED),
            ('set mode 255', 'set', setting(mode=255), INVALID, REFUSED),
            ('set label with leading NUL', 'set', setting(label='\0sponge'), INVALID, REFUSED),
            ('set label of 1 MB', 'set', setting(label=HUGE), INVALID, REFUSED),
            ('set empty label', 'set', setting(label=''), INVALID, REFUSED),
            ('set BY_COST ignores a NaN stiffness', 'set', setting(label='concrete', safety_cost=0.5, stiffness=NAN),
             OK, WRITE),
        ]

        # get and list
        rows += [
            ('get empty label', 'get', dict(label=''), INVALID, REFUSED),
            ('get label with leading NUL', 'get', dict(label='\0sponge'), INVALID, REFUSED),
            ('get label of 1 MB', 'get', dict(label=HUGE), INVALID, REFUSED),
            ('get unknown label', 'get', dict(label='lava'), OK, READ),
            ('list trials of a label with NUL', 'list', dict(include_trials=True, label='sponge\0'), INVALID, REFUSED),
            ('list trials of a 1 MB label', 'list', dict(include_trials=True, label=HUGE), INVALID, REFUSED),
            ('list without trials ignores the label', 'list', dict(include_trials=False, label='\0'), OK, READ),
        ]

        # reset (no accepted row: the table must keep its content)
        rows += [
            ('reset unconfirmed', 'reset', dict(confirm=False, label=''), CONFIRM, REFUSED),
            ('reset label with leading NUL', 'reset', dict(confirm=True, label='\0sponge'), INVALID, REFUSED),
            ('reset label of 1 MB', 'reset', dict(confirm=True, label=HUGE), INVALID, REFUSED),
            ('reset label not stored', 'reset', dict(confirm=True, label='lava'), NOT_FOUND, REFUSED),
        ]

        # export: special files, bad paths, mode bits (the node may run as root)
        rows += [
            ('export empty path', 'export', dict(path='', overwrite=True), INVALID, REFUSED),
            ('export path with NUL', 'export', dict(path=good_export + '\0.yaml', overwrite=True), INVALID, REFUSED),
            ('export path of 1 MB', 'export', dict(path=HUGE, overwrite=True), INVALID, REFUSED),
            ('export over /dev/null', 'export', dict(path='/dev/null', overwrite=True), STORAGE, REFUSED),
            ('export to /dev/null', 'export', dict(path='/dev/null', overwrite=False), STORAGE, REFUSED),
            ('export over a directory', 'export', dict(path=self.scratch, overwrite=True), STORAGE, REFUSED),
            ('export into a missing directory', 'export', dict(path='/nonexistent_dir/x.yaml', overwrite=True),
             STORAGE, REFUSED),
            ('export over a read-only file', 'export', dict(path=readonly_file, overwrite=True), STORAGE, REFUSED),
            ('export into a read-only directory', 'export',
             dict(path=os.path.join(readonly_dir, 'x.yaml'), overwrite=False), STORAGE, REFUSED),
            ('export to a new file', 'export', dict(path=good_export, overwrite=False), OK, READ),
            ('export over an existing file without overwrite', 'export', dict(path=good_export, overwrite=False),
             STORAGE, REFUSED),
        ]

        # import: special files, bad files, out-of-range fields
        bad_exports = [
            ('denormal dF', dict(delta_force='1e-320', delta_position='1', stiffness='1e-320')),
            ('dF 1e308 over dP 1e-308', dict(delta_force='1e308', delta_position='1e-308', stiffness='1e316')),
            ('stiffness .inf', dict(stiffness='.inf')),
            ('stiffness .nan', dict(stiffness='.nan')),
            ('label with NUL', dict(label='"spo\\0nge"')),
            ('label with a newline', dict(label='"a\\nb"')),
        ]
        for what, fields in bad_exports:
            path = self.scratch_file('bad_%d.yaml' % len(rows), export_text(**fields))
            rows.append(('import a file with %s' % what, 'import', dict(path=path), INVALID, REFUSED))
        rows += [
            ('import empty path', 'import', dict(path=''), INVALID, REFUSED),
            ('import path with NUL', 'import', dict(path=good_export + '\0x'), INVALID, REFUSED),
            ('import /dev/null', 'import', dict(path='/dev/null'), STORAGE, REFUSED),
            ('import /dev/zero', 'import', dict(path='/dev/zero'), STORAGE, REFUSED),
            ('import a directory', 'import', dict(path=self.scratch), STORAGE, REFUSED),
            ('import a FIFO without writer (must not block)', 'import', dict(path=fifo), STORAGE, REFUSED),
            ('import a missing file', 'import', dict(path='/nonexistent_dir/x.yaml'), NOT_FOUND, REFUSED),
            ('import a file that is not YAML', 'import', dict(path=not_yaml), INVALID, REFUSED),
            ('import our own export again (duplicates)', 'import', dict(path=good_export), OK, WRITE),
        ]
        return rows

    def seed(self):
        self.assertEqual(self.db.reset(confirm=True, label='').status.code, OK)
        for label, force, position, stiffness in (('sponge', 18.1, 2.24e-3, 0.0), ('metal_frame', 107.0, 3.82e-3, 2.81e4)):
            response = self.db.record(label, force, position, stiffness)
            self.assertEqual(response.status.code, OK, response.status.message)
        self.assertEqual(self.db.set(**setting(label='concrete', safety_cost=0.0)).status.code, OK)
        self.wait_for_latched(self.stored()[0])  # every message of the seeding has arrived

    def test_hostile_requests(self):
        self.seed()
        rows = self.rows()
        started = time.monotonic()
        self.run_table(rows)
        rospy.loginfo('fuzz table: %d rows in %.1f s, slowest call %.3f s (%s); limit %.1f s',
                      len(rows), time.monotonic() - started, self.slowest[0], self.slowest[1], CALL_LIMIT)
        # Their status: the files the table refused to touch are as they were.
        self.assertTrue(stat.S_ISCHR(os.stat('/dev/null').st_mode), '/dev/null is no longer a device')
        with open(os.path.join(self.scratch, 'readonly.yaml')) as handle:
            self.assertEqual(handle.read(), 'precious\n')
        self.assertEqual(stat.S_IMODE(os.stat(os.path.join(self.scratch, 'readonly.yaml')).st_mode), 0o444)
        self.assertEqual(os.listdir(os.path.join(self.scratch, 'readonly_dir')), [])

    def test_randomised_requests(self):
        calls = rospy.get_param('~random_calls', 25)
        self.assertGreater(calls, 0, '~random_calls must be > 0')
        generator = random.Random(rospy.get_param('~seed', 1))
        self.seed()
        numbers = HOSTILE_NUMBERS + [0.0, 1e-3, 1e-6, 1.0, 18.1, 2.24e-3, 8.08e3, 1e6, 1e9, 1.5e9]
        labels = ['sponge', 'board', 'metal_frame', 'concrete', '', '\0sponge', 'spo\0nge', 'a\nb', 'x' * 129, HUGE,
                  'Schaumstoff_\u00e4']
        paths = ['', '/dev/null', '/dev/zero', self.scratch, '/nonexistent_dir/x.yaml', HUGE, 'a\0b',
                 os.path.join(self.scratch, 'soak_export.yaml')]
        pick = generator.choice

        def quaternion():
            return pick([(0, 0, 0, 1), (0, 0, 0, 0), (NAN, 0, 0, 1), (0, 0, 0.7071068, 0.7071068), (1e300, 0, 0, 0)])

        def request():
            service = pick(sorted(DOCUMENTED))
            if service == 'record_trial':
                fields = trial(label=pick(labels), delta_force=pick(numbers), delta_position=pick(numbers),
                               stiffness=pick([0.0, 0.0] + numbers), source=pick(['', 'fuzz', '\0', HUGE]),
                               frame=pick(['map', '', 'no_such_frame', 'map\0']),
                               position=(pick(numbers), pick(numbers), pick(numbers)), orientation=quaternion())
            elif service == 'set':
                fields = setting(label=pick(labels), mode=pick([0, 1, 2, 255]), safety_cost=pick(numbers),
                                 stiffness=pick(numbers))
            elif service in ('get',):
                fields = dict(label=pick(labels))
            elif service == 'list':
                fields = dict(include_trials=pick([True, False]), label=pick(labels))
            elif service == 'reset':
                # a confirmed reset of everything would leave nothing to protect: single labels only
                fields = dict(confirm=generator.random() < 0.2, label=pick([label for label in labels if label]))
            elif service == 'export':
                fields = dict(path=pick(paths), overwrite=pick([True, False]))
            else:
                fields = dict(path=pick(paths))
            return service, fields

        type(self).slowest = (0.0, '')
        codes = collections.Counter()
        started = time.monotonic()
        for i in range(calls):
            service, fields = request()
            name = 'random call %d (%s)' % (i, service)
            effect = READ if service in ('get', 'list', 'export') else WRITE
            codes[self.check(service, fields, None, effect, name).status.code] += 1
        rospy.loginfo('fuzz random: %d random calls (seed %d) in %.1f s, slowest call %.3f s (%s); codes %s', calls,
                      rospy.get_param('~seed', 1), time.monotonic() - started, self.slowest[0], self.slowest[1],
                      dict(sorted(codes.items())))


if __name__ == '__main__':
    rostest.rosrun('safe_locomotion', 'safety_cost_db_fuzz', TestSafetyCostDbFuzz)
