#!/usr/bin/env python3
"""rostest: the safety_cost_db node records the paper's Table IV trials, lists them, keeps them
across a restart, and shows them on its latched table topic; bad requests get a status, not a crash."""
import math
import os
import sys
import threading
import unittest

import rospy
import rostest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from db_test_support import DbClient, kill_and_wait_for_respawn  # noqa: E402

from safe_locomotion.msg import MaterialCostArray, Status  # noqa: E402
from safe_locomotion.srv import SetMaterialCostRequest  # noqa: E402


class LatchedTable:
    """Keeps the latest table published on the latched topic."""

    def __init__(self):
        self.latest = None
        self.event = threading.Event()
        self.subscriber = rospy.Subscriber('/safety_cost_db/table', MaterialCostArray, self._received)

    def _received(self, message):
        self.latest = message
        self.event.set()

    def wait_for(self, predicate, timeout=10.0):
        deadline = rospy.Time.now() + rospy.Duration(timeout)
        while rospy.Time.now() < deadline and not rospy.is_shutdown():
            if self.latest is not None and predicate(self.latest):
                return self.latest
            rospy.sleep(0.05)
        return self.latest


class TestSafetyCostDbNode(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('test_safety_cost_db_node')
        cls.db = DbClient()

    def setUp(self):
        response = self.db.reset(confirm=True, label='')
        self.assertEqual(response.status.code, Status.OK, response.status.message)

    def record_table_iv(self):
        sponge = self.db.record('sponge', 18.1, 2.24e-3)
        self.assertEqual(sponge.status.code, Status.OK, sponge.status.message)
        metal = self.db.record('metal_frame', 107.0, 3.82e-3, stiffness=2.81e4)
        self.assertEqual(metal.status.code, Status.OK, metal.status.message)
        return sponge, metal

    def test_table_iv_through_services_survives_restart_and_is_latched(self):
        sponge, metal = self.record_table_iv()
        self.assertAlmostEqual(sponge.trial.stiffness, 8.08e3, delta=0.005 * 8.08e3)
        self.assertAlmostEqual(sponge.trial.safety_cost, 8.59, delta=0.01)
        self.assertAlmostEqual(metal.trial.safety_cost, 2.35, delta=0.01)

        costs = self.db.costs()
        self.assertEqual(sorted(costs), ['metal_frame', 'sponge'])
        self.assertAlmostEqual(costs['sponge'].safety_cost, 8.59, delta=0.01)
        self.assertAlmostEqual(costs['metal_frame'].safety_cost, 2.35, delta=0.01)
        self.assertTrue(costs['sponge'].known)
        self.assertEqual(costs['sponge'].trial_count, 1)

        kill_and_wait_for_respawn(self.db)
        costs = self.db.costs()
        self.assertAlmostEqual(costs['sponge'].safety_cost, 8.59, delta=0.01)
        self.assertAlmostEqual(costs['metal_frame'].safety_cost, 2.35, delta=0.01)

        # A late subscriber gets the whole table at once (latched), also after the restart.
        table = LatchedTable().wait_for(lambda t: len(t.materials) == 2)
        self.assertIsNotNone(table, 'no message on the latched table topic')
        shown = {m.label: m.safety_cost for m in table.materials}
        self.assertAlmostEqual(shown.get('sponge', math.nan), 8.59, delta=0.01)
        self.assertAlmostEqual(shown.get('metal_frame', math.nan), 2.35, delta=0.01)
        self.assertAlmostEqual(table.weight, 5.0)
        self.assertAlmostEqual(table.stiffness_offset, 4.5e4)

    def test_unknown_label_is_not_cost_zero(self):
        self.db.set(label='floor', mode=SetMaterialCostRequest.BY_COST, safety_cost=0.0, stiffness=0.0)
        floor = self.db.get(label='floor')
        board = self.db.get(label='board')
        self.assertEqual(floor.status.code, Status.OK)
        self.assertTrue(floor.material.known)
        self.assertEqual(floor.material.safety_cost, 0.0)
        self.assertEqual(board.status.code, Status.OK)
        self.assertFalse(board.material.known)

    def test_bad_requests_change_nothing(self):
        self.record_table_iv()
        before = self.db.list(include_trials=True, label='').trials
        bad_trials = [('', 18.1, 2.24e-3, 0.0), ('sponge', math.nan, 2.24e-3, 0.0),
                      ('sponge', 18.1, -1e-3, 0.0), ('sponge', 18.1, 2.24e-3, -5.0),
                      ('sponge', 18.1, 2.24e-3, 2.0e4)]  # last: k disagrees with dF/dP
        for label, force, position, stiffness in bad_trials:
            response = self.db.record(label, force, position, stiffness)
            self.assertEqual(response.status.code, Status.INVALID_ARGUMENT, (label, force, position, stiffness))
            self.assertTrue(response.status.message)
        bad_set = self.db.set(label='sponge', mode=SetMaterialCostRequest.BY_COST, safety_cost=-1.0, stiffness=0.0)
        self.assertEqual(bad_set.status.code, Status.INVALID_ARGUMENT)
        bad_mode = self.db.set(label='sponge', mode=7, safety_cost=1.0, stiffness=0.0)
        self.assertEqual(bad_mode.status.code, Status.INVALID_ARGUMENT)
        unconfirmed = self.db.reset(confirm=False, label='')
        self.assertEqual(unconfirmed.status.code, Status.CONFIRMATION_REQUIRED)
        missing = self.db.import_(path='/nonexistent/export.yaml')
        self.assertNotEqual(missing.status.code, Status.OK)
        after = self.db.list(include_trials=True, label='').trials
        self.assertEqual([t.id for t in after], [t.id for t in before])
        self.assertAlmostEqual(self.db.costs()['sponge'].safety_cost, 8.59, delta=0.01)

    def test_export_reset_import_round_trip(self):
        self.record_table_iv()
        path = os.path.join(os.environ.get('ROS_HOME', '/tmp'), 'rostest_export_%d.yaml' % os.getpid())
        exported = self.db.export(path=path, overwrite=True)
        self.assertEqual(exported.status.code, Status.OK, exported.status.message)
        self.assertEqual(exported.trials, 2)
        refused = self.db.export(path=path, overwrite=False)
        self.assertNotEqual(refused.status.code, Status.OK)
        reset = self.db.reset(confirm=True, label='')
        self.assertEqual((reset.materials_deleted, reset.trials_deleted), (2, 2))
        self.assertTrue(os.path.exists(reset.backup_path), reset.backup_path)
        self.assertEqual(self.db.costs(), {})
        imported = self.db.import_(path=path)
        self.assertEqual(imported.status.code, Status.OK, imported.status.message)
        self.assertEqual(imported.trials_added, 2)
        again = self.db.import_(path=path)
        self.assertEqual((again.trials_added, again.trials_skipped), (0, 2))
        costs = self.db.costs()
        self.assertAlmostEqual(costs['sponge'].safety_cost, 8.59, delta=0.01)
        self.assertAlmostEqual(costs['metal_frame'].safety_cost, 2.35, delta=0.01)
        os.remove(path)


if __name__ == '__main__':
    rostest.rosrun('safe_locomotion', 'safety_cost_db_services', TestSafetyCostDbNode)
