#!/usr/bin/env python3
"""rostest: safety_cost_db on a file that is not a database, or in a missing directory, answers every
service with STORAGE_ERROR and a message naming the path, keeps running, and leaves the file as it was."""
import os
import sys
import unittest

import rosnode
import rospy
import rostest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from db_test_support import DbClient  # noqa: E402

from safe_locomotion.msg import Status  # noqa: E402
from safe_locomotion.srv import SetMaterialCostRequest  # noqa: E402

TEXT = b'This file is not a database: safety_cost_db must refuse it and leave it exactly as it is.\n'


class TestSafetyCostDbBadFile(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('test_safety_cost_db_bad_file')

    def check_refuses_everything(self, node, path_fragment):
        db = DbClient(node)
        responses = [
            db.record('sponge', 18.1, 2.24e-3),
            db.get(label='sponge'),
            db.set(label='sponge', mode=SetMaterialCostRequest.BY_COST, safety_cost=1.0, stiffness=0.0),
            db.list(include_trials=True, label=''),
            db.reset(confirm=True, label=''),
            db.export(path='/tmp/unused_export.yaml', overwrite=True),
        ]
        for response in responses:
            self.assertEqual(response.status.code, Status.STORAGE_ERROR, type(response).__name__)
            self.assertIn(path_fragment, response.status.message)
        self.assertTrue(rosnode.rosnode_ping(node, max_count=1), node + ' died')

    def test_text_file_is_refused_and_untouched(self):
        path = rospy.get_param('~text_file')
        self.check_refuses_everything('/db_on_text_file', 'not_a_database.db')
        with open(path, 'rb') as handle:
            self.assertEqual(handle.read(), TEXT)
        self.assertFalse(os.path.exists(path + '-wal'))

    def test_missing_directory_is_reported(self):
        self.check_refuses_everything('/db_in_missing_directory', '/nonexistent_safe_locomotion_dir')
        self.assertFalse(os.path.exists('/nonexistent_safe_locomotion_dir'))


if __name__ == '__main__':
    rostest.rosrun('safe_locomotion', 'safety_cost_db_bad_file', TestSafetyCostDbBadFile)
