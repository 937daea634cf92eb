#include "safe_locomotion/ros/safety_cost_db_ros.hpp"

#include "safe_locomotion/ros/safety_conversions.hpp"
#include "safe_locomotion/safety/text_check.hpp"

#include <safe_locomotion/MaterialCostArray.h>

#include <cmath>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>

namespace safe_locomotion {
namespace {

using ros_conversions::toMsg;

std::string defaultDatabasePath() {
  const char* ros_home = std::getenv("ROS_HOME");
  const char* home = std::getenv("HOME");
  const std::filesystem::path base = ros_home ? std::filesystem::path(ros_home)
                                              : std::filesystem::path(home ? home : ".") / ".ros";
  return (base / "safe_locomotion" / "safety_costs.db").string();
}

// Counts a request's outcome and logs failures once, concisely.
bool finish(const Status& status, const char* service, std::uint64_t* failed) {
  if (status.code != Status::OK) {
    ++*failed;
    ROS_WARN_NAMED("safety_cost_db", "%s: %s", service, status.message.c_str());
  }
  return true;  // the response carries the status; a false return would hide it from the client
}

// Runs a request's body. The core never throws; should anything else (a bug, memory) throw, the
// client still gets a response with INTERNAL_ERROR instead of a failed service call.
template <typename Body>
void answer(Status* status, Body&& body) {
  try {
    body();
  } catch (const std::exception& error) {
    status->code = Status::INTERNAL_ERROR;
    status->message = safety::printableText(std::string("internal error (please report it): ") + error.what());
  }
}

}  // namespace

SafetyCostDbRos::SafetyCostDbRos(ros::NodeHandle private_nh) : private_nh_(private_nh) {
  if (!loadParams()) return;
  configured_ = true;
  openDatabase();

  table_publisher_ = private_nh_.advertise<MaterialCostArray>("table", 1, /*latch=*/true);
  services_.push_back(private_nh_.advertiseService("get", &SafetyCostDbRos::get, this));
  services_.push_back(private_nh_.advertiseService("set", &SafetyCostDbRos::set, this));
  services_.push_back(private_nh_.advertiseService("list", &SafetyCostDbRos::list, this));
  services_.push_back(private_nh_.advertiseService("record_trial", &SafetyCostDbRos::recordTrial, this));
  services_.push_back(private_nh_.advertiseService("reset", &SafetyCostDbRos::reset, this));
  services_.push_back(private_nh_.advertiseService("export", &SafetyCostDbRos::exportDatabase, this));
  services_.push_back(private_nh_.advertiseService("import", &SafetyCostDbRos::importDatabase, this));

  diagnostics_.setHardwareID("safety_cost_db");
  diagnostics_.add("database", this, &SafetyCostDbRos::diagnose);
  diagnostics_timer_ = private_nh_.createTimer(ros::Duration(1.0), [this](const ros::TimerEvent&) {
    diagnostics_.update();
  });
  publishTable();
}

bool SafetyCostDbRos::loadParams() {
  private_nh_.param("database_path", database_path_, defaultDatabasePath());
  private_nh_.param("weight", parameters_.weight, safety::SafetyCostParameters{}.weight);
  private_nh_.param("stiffness_offset", parameters_.stiffness_offset, safety::SafetyCostParameters{}.stiffness_offset);
  if (database_path_.empty()) {
    ROS_ERROR_NAMED("safety_cost_db", "parameter ~database_path must not be empty");
    return false;
  }
  const std::string error = safety::validate(parameters_);
  if (!error.empty()) {
    ROS_ERROR_NAMED("safety_cost_db", "invalid parameters: %s", error.c_str());
    return false;
  }
  return true;
}

void SafetyCostDbRos::openDatabase() {
  // Only the default location is created: a user-given directory that is missing is a mistake to report.
  if (!private_nh_.hasParam("database_path")) {
    std::error_code ignored;
    std::filesystem::create_directories(std::filesystem::path(database_path_).parent_path(), ignored);
  }
  const safety::Outcome outcome = safety_storage::SafetyCostDatabase::open(database_path_, parameters_, &database_);
  if (outcome) {
    open_error_.clear();
    ROS_INFO_NAMED("safety_cost_db", "safety-cost database %s (w = %.3g, k_off = %.3g N/m)",
                   database_path_.c_str(), parameters_.weight, parameters_.stiffness_offset);
  } else {
    database_.reset();
    open_error_ = outcome.message;
    ROS_ERROR_NAMED("safety_cost_db", "database unavailable, every request will fail: %s", open_error_.c_str());
  }
}

bool SafetyCostDbRos::databaseAvailable(Status* status) {
  ++requests_;
  if (database_) return true;
  status->code = Status::STORAGE_ERROR;
  status->message = "database " + database_path_ + " is unavailable: " + open_error_;
  return false;
}

void SafetyCostDbRos::publishTable() {
  std::vector<safety_storage::MaterialEntry> entries;
  if (database_ && database_->list(&entries)) table_publisher_.publish(toMsg(entries, parameters_));
}

void SafetyCostDbRos::diagnose(diagnostic_updater::DiagnosticStatusWrapper& status) {
  if (!database_) {
    status.summary(diagnostic_msgs::DiagnosticStatus::ERROR, "database unavailable: " + open_error_);
  } else {
    const safety::Outcome check = database_->integrityCheck();
    status.summary(check ? diagnostic_msgs::DiagnosticStatus::OK : diagnostic_msgs::DiagnosticStatus::ERROR,
                   check ? "database open" : check.message);
  }
  status.add("path", database_path_);
  status.add("requests", requests_);
  status.add("failed requests", failed_requests_);
}

bool SafetyCostDbRos::get(GetMaterialCost::Request& request, GetMaterialCost::Response& response) {
  if (databaseAvailable(&response.status)) answer(&response.status, [&] {
    safety_storage::MaterialEntry entry;
    response.status = toMsg(database_->get(request.label, &entry));
    response.material = toMsg(entry);
  });
  return finish(response.status, "get", &failed_requests_);
}

bool SafetyCostDbRos::set(SetMaterialCost::Request& request, SetMaterialCost::Response& response) {
  if (databaseAvailable(&response.status)) answer(&response.status, [&] {
    safety_storage::MaterialEntry entry;
    safety::Outcome outcome;
    if (request.mode == SetMaterialCost::Request::BY_COST) {
      outcome = database_->setCost(request.label, request.safety_cost, &entry);
    } else if (request.mode == SetMaterialCost::Request::BY_STIFFNESS) {
      outcome = database_->setStiffness(request.label, request.stiffness, &entry);
    } else {
      outcome = safety::Outcome::error(safety::OutcomeCode::kInvalidArgument,
                                       "mode must be BY_COST (0) or BY_STIFFNESS (1), got " + std::to_string(request.mode));
    }
    response.status = toMsg(outcome);
    response.material = toMsg(entry);
    if (outcome) publishTable();
  });
  return finish(response.status, "set", &failed_requests_);
}

bool SafetyCostDbRos::list(ListMaterialCosts::Request& request, ListMaterialCosts::Response& response) {
  if (databaseAvailable(&response.status)) answer(&response.status, [&] {
    std::vector<safety_storage::MaterialEntry> entries;
    safety::Outcome outcome = database_->list(&entries);
    response.table = toMsg(entries, parameters_);
    if (outcome && request.include_trials) {
      std::vector<safety::Trial> trials;
      outcome = database_->trials(request.label, &trials);
      response.trials.reserve(trials.size());
      for (const auto& trial : trials) response.trials.push_back(toMsg(trial));
    }
    response.status = toMsg(outcome);
  });
  return finish(response.status, "list", &failed_requests_);
}

bool SafetyCostDbRos::recordTrial(RecordTrial::Request& request, RecordTrial::Response& response) {
  if (databaseAvailable(&response.status)) answer(&response.status, [&] {
    AscertainmentTrial message;
    message.label = request.label;
    message.foothold = request.foothold;
    message.delta_force = request.delta_force;
    message.delta_position = request.delta_position;
    message.stiffness = request.stiffness;
    message.source = request.source;
    safety::Trial trial = ros_conversions::trialFromMsg(message);
    safety_storage::MaterialEntry entry;
    const safety::Outcome outcome = database_->recordTrial(&trial, &entry);
    response.status = toMsg(outcome);
    if (outcome) {
      response.trial = toMsg(trial);
      response.material = toMsg(entry);
      ROS_INFO_NAMED("safety_cost_db", "trial %ld: %s k = %.3g N/m, c_s = %.2f (material: %.2f over %u trials)",
                     static_cast<long>(trial.id), trial.label.c_str(), trial.stiffness, trial.safety_cost,
                     entry.safety_cost, entry.trial_count);
      publishTable();
    }
  });
  return finish(response.status, "record_trial", &failed_requests_);
}

bool SafetyCostDbRos::reset(ResetDatabase::Request& request, ResetDatabase::Response& response) {
  if (databaseAvailable(&response.status)) answer(&response.status, [&] {
    safety_storage::ResetReport report;
    const safety::Outcome outcome = database_->reset(request.confirm, request.label, &report);
    response.status = toMsg(outcome);
    response.materials_deleted = report.materials_deleted;
    response.trials_deleted = report.trials_deleted;
    response.backup_path = report.backup_path;
    if (outcome && report.materials_deleted > 0) {
      ROS_WARN_NAMED("safety_cost_db", "reset: deleted %u materials and %u trials (backup: %s)",
                     report.materials_deleted, report.trials_deleted, report.backup_path.c_str());
      publishTable();
    }
  });
  return finish(response.status, "reset", &failed_requests_);
}

bool SafetyCostDbRos::exportDatabase(ExportDatabase::Request& request, ExportDatabase::Response& response) {
  if (databaseAvailable(&response.status)) answer(&response.status, [&] {
    safety_storage::TransferReport report;
    response.status = toMsg(database_->exportYaml(request.path, request.overwrite, &report));
    response.materials = report.materials;
    response.trials = report.trials_added;
  });
  return finish(response.status, "export", &failed_requests_);
}

bool SafetyCostDbRos::importDatabase(ImportDatabase::Request& request, ImportDatabase::Response& response) {
  if (databaseAvailable(&response.status)) answer(&response.status, [&] {
    safety_storage::TransferReport report;
    const safety::Outcome outcome = database_->importYaml(request.path, &report);
    response.status = toMsg(outcome);
    response.trials_added = report.trials_added;
    response.trials_skipped = report.trials_skipped;
    std::vector<safety_storage::MaterialEntry> entries;
    if (database_->list(&entries)) response.table = toMsg(entries, parameters_);
    if (outcome && report.materials > 0) publishTable();
  });
  return finish(response.status, "import", &failed_requests_);
}

}  // namespace safe_locomotion
