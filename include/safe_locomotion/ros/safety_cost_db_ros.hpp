// ROS wrapper of the safety-cost database: parameters, services, the latched table topic, diagnostics.
#pragma once

#include "safe_locomotion/safety_storage/safety_cost_database.hpp"

#include <diagnostic_updater/diagnostic_updater.h>
#include <ros/ros.h>
#include <safe_locomotion/ExportDatabase.h>
#include <safe_locomotion/GetMaterialCost.h>
#include <safe_locomotion/ImportDatabase.h>
#include <safe_locomotion/ListMaterialCosts.h>
#include <safe_locomotion/RecordTrial.h>
#include <safe_locomotion/ResetDatabase.h>
#include <safe_locomotion/SetMaterialCost.h>

#include <memory>
#include <string>

namespace safe_locomotion {

class SafetyCostDbRos {
 public:
  /// Reads parameters from `private_nh`, opens the database, advertises everything.
  explicit SafetyCostDbRos(ros::NodeHandle private_nh);

  /// False when a parameter was invalid: the node must exit (nothing was advertised).
  bool configured() const { return configured_; }

 private:
  bool loadParams();
  void openDatabase();
  /// Status for a request when the database could not be opened; OK otherwise.
  bool databaseAvailable(Status* status);
  void publishTable();
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status);

  bool get(GetMaterialCost::Request& request, GetMaterialCost::Response& response);
  bool set(SetMaterialCost::Request& request, SetMaterialCost::Response& response);
  bool list(ListMaterialCosts::Request& request, ListMaterialCosts::Response& response);
  bool recordTrial(RecordTrial::Request& request, RecordTrial::Response& response);
  bool reset(ResetDatabase::Request& request, ResetDatabase::Response& response);
  bool exportDatabase(ExportDatabase::Request& request, ExportDatabase::Response& response);
  bool importDatabase(ImportDatabase::Request& request, ImportDatabase::Response& response);

  ros::NodeHandle private_nh_;
  std::string database_path_;
  safety::SafetyCostParameters parameters_;
  std::unique_ptr<safety_storage::SafetyCostDatabase> database_;
  std::string open_error_;  // why the database is unavailable; empty when open
  bool configured_{false};
  std::uint64_t requests_{0};
  std::uint64_t failed_requests_{0};

  ros::Publisher table_publisher_;
  std::vector<ros::ServiceServer> services_;
  diagnostic_updater::Updater diagnostics_;
  ros::Timer diagnostics_timer_;
};

}  // namespace safe_locomotion
