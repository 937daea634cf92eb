#!/usr/bin/env python3
"""rostest: SIGKILL safety_cost_db during a burst of 1,000 record_trial calls. After the restart every
acknowledged trial is present with its values, and PRAGMA integrity_check says ok."""
import os
import sqlite3
import sys
import threading
import unittest

import rospy
import rostest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from db_test_support import DbClient, kill_and_wait_for_respawn  # noqa: E402

from safe_locomotion.msg import Status  # noqa: E402

BURST = 1000
KILL_AFTER_ACKS = 400


class TestSafetyCostDbDurability(unittest.TestCase):

    def test_sigkill_during_burst_loses_no_acknowledged_trial(self):
        rospy.init_node('test_safety_cost_db_durability')
        db = DbClient()
        self.assertEqual(db.reset(confirm=True, label='').status.code, Status.OK)

        acknowledged = {}  # trial id -> (label, dF, dP)
        failures = []
        enough = threading.Event()

        def burst():
            for i in range(BURST):
                label = ('sponge', 'board', 'metal_frame')[i % 3]
                delta_force = 50.0 + i * 0.01
                delta_position = 1e-3 * (2.0 + (i % 7) * 0.5)
                try:
                    response = db.record(label, delta_force, delta_position, x=i * 1e-3)
                except (rospy.ServiceException, rospy.ROSException) as error:
                    failures.append(str(error))  # the node was down: not acknowledged
                    continue
                if response.status.code == Status.OK:
                    acknowledged[response.trial.id] = (label, delta_force, delta_position)
                if len(acknowledged) >= KILL_AFTER_ACKS:
                    enough.set()

        thread = threading.Thread(target=burst)
        thread.start()
        self.assertTrue(enough.wait(120.0), 'burst too slow: %d acks' % len(acknowledged))
        acks_before_kill = len(acknowledged)
        kill_and_wait_for_respawn(db)
        thread.join(240.0)
        self.assertFalse(thread.is_alive())
        rospy.loginfo('durability: %d acks before SIGKILL, %d in all, %d calls refused while down',
                      acks_before_kill, len(acknowledged), len(failures))
        self.assertLess(acks_before_kill, BURST, 'the kill came after the burst')
        self.assertGreater(len(acknowledged), acks_before_kill, 'no trial was recorded after the restart')

        stored = {t.id: t for t in db.list(include_trials=True, label='').trials}
        missing = [i for i in acknowledged if i not in stored]
        self.assertEqual(missing, [], 'acknowledged trials lost')
        for trial_id, (label, delta_force, delta_position) in acknowledged.items():
            trial = stored[trial_id]
            self.assertEqual(trial.label, label)
            self.assertAlmostEqual(trial.delta_force, delta_force, places=9)
            self.assertAlmostEqual(trial.delta_position, delta_position, places=12)
        # At most the one call in flight at the kill was stored without its acknowledgement.
        self.assertLessEqual(len(stored) - len(acknowledged), 1)

        path = rospy.get_param('~database_path')
        connection = sqlite3.connect('file:%s?mode=ro' % path, uri=True)
        try:
            self.assertEqual(connection.execute('PRAGMA integrity_check').fetchone()[0], 'ok')
            self.assertEqual(connection.execute('SELECT COUNT(*) FROM trials').fetchone()[0], len(stored))
        finally:
            connection.close()


if __name__ == '__main__':
    rostest.rosrun('safe_locomotion', 'safety_cost_db_durability', TestSafetyCostDbDurability)
