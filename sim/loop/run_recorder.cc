#include "sim/loop/run_recorder.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "sim/output/atomic_file.h"

namespace dve {

struct RunRecorder::File {
  std::string path;
  std::FILE* handle = nullptr;
  ~File() {
    if (handle != nullptr) std::fclose(handle);
  }
};

namespace {

// Time [s] with nanosecond resolution, exact for TimeNs.
std::string Seconds(TimeNs t) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%lld.%09lld", static_cast<long long>(t / kNsPerSecond),
                static_cast<long long>(t % kNsPerSecond));
  return buffer;
}

void PrintVector(std::FILE* f, const Eigen::VectorXd& v, const char* separator) {
  for (Eigen::Index i = 0; i < v.size(); ++i) std::fprintf(f, "%s%.9g", separator, v[i]);
}

constexpr const char* kTumHeader = "# timestamp tx ty tz qx qy qz qw\n";

// One TUM line: t [s], p [m], q as x y z w.
void PrintTumPose(std::FILE* f, TimeNs t, const Eigen::Vector3d& p, const Eigen::Quaterniond& q) {
  std::fputs(Seconds(t).c_str(), f);
  PrintVector(f, p, " ");
  PrintVector(f, Eigen::Vector4d(q.x(), q.y(), q.z(), q.w()), " ");
  std::fputc('\n', f);
}

}  // namespace

RunRecorder::RunRecorder(const std::string& directory) : directory_(directory) {
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error || !std::filesystem::is_directory(directory)) {
    throw std::runtime_error("cannot create run directory '" + directory + "': " +
                             error.message());
  }
}

RunRecorder::~RunRecorder() = default;

RunRecorder::File& RunRecorder::Open(std::unique_ptr<File>& file, const std::string& name,
                                     const char* header) {
  if (!file) {
    file = std::make_unique<File>();
    file->path = directory_ + "/" + name;
    file->handle = std::fopen(file->path.c_str(), "w");
    if (file->handle == nullptr) {
      throw std::runtime_error("cannot write '" + file->path + "': " + std::strerror(errno));
    }
    std::fputs(header, file->handle);
  }
  return *file;
}

void RunRecorder::WriteText(const std::string& file_name, const std::string& text) const {
  WriteFileAtomically(directory_ + "/" + file_name, text);
}

void RunRecorder::RecordTruth(const TruthState& truth) {
  std::FILE* csv = Open(truth_csv_, "truth.csv",
                        "t_s,p_x,p_y,p_z,q_w,q_x,q_y,q_z,v_x,v_y,v_z,w_x,w_y,w_z\n")
                       .handle;
  const Eigen::Quaterniond& q = truth.q_WB;
  std::fputs(Seconds(truth.t).c_str(), csv);
  PrintVector(csv, truth.p_WB, ",");
  PrintVector(csv, Eigen::Vector4d(q.w(), q.x(), q.y(), q.z()), ",");
  PrintVector(csv, truth.v_WB_W, ",");
  PrintVector(csv, truth.w_WB_B, ",");
  std::fputc('\n', csv);

  PrintTumPose(Open(truth_tum_, "truth.tum", kTumHeader).handle, truth.t, truth.p_WB, q);
}

void RunRecorder::Flush() {
  for (const std::unique_ptr<File>* f : {&truth_csv_, &truth_tum_, &reference_csv_,
                                         &reference_tum_, &commands_csv_, &estimate_csv_,
                                         &estimate_tum_, &frames_csv_}) {
    // A failed write (full disk, file-size limit) sticks to the stream until it is checked.
    errno = 0;
    if (*f && (std::fflush((*f)->handle) != 0 || std::ferror((*f)->handle))) {
      throw std::runtime_error("cannot write '" + (*f)->path + "': " +
                               (errno != 0 ? std::strerror(errno) : "write error"));
    }
  }
}

void RunRecorder::RecordEstimate(const StateEstimate& x) {
  std::FILE* csv = Open(estimate_csv_, "estimate.csv",
                        "t_s,p_x,p_y,p_z,q_w,q_x,q_y,q_z,v_x,v_y,v_z,sigma_p_x,sigma_p_y,"
                        "sigma_p_z,sigma_roll,sigma_pitch,sigma_yaw,status\n")
                       .handle;
  const Eigen::Quaterniond& q = x.q_WB;
  std::fputs(Seconds(x.t).c_str(), csv);
  PrintVector(csv, x.p_WB, ",");
  PrintVector(csv, Eigen::Vector4d(q.w(), q.x(), q.y(), q.z()), ",");
  PrintVector(csv, x.v_WB_W, ",");
  PrintVector(csv, x.covariance.diagonal().head<6>().cwiseMax(0.0).cwiseSqrt(), ",");
  std::fprintf(csv, ",%d\n", static_cast<int>(x.status));

  PrintTumPose(Open(estimate_tum_, "estimate.tum", kTumHeader).handle, x.t, x.p_WB, q);
}

void RunRecorder::RecordFrame(const filter::FrameReport& r, double mean_grey,
                              double render_mean_grey, const TrackAuditStats& audit) {
  std::FILE* csv =
      Open(frames_csv_, "frames.csv",
           "t_s,detected_visual,detected_depth,detected_multimodal,matched_visual,"
           "matched_depth,matched_multimodal,gated_visual,gated_depth,gated_multimodal,"
           "used_visual,used_depth,used_multimodal,initialised_visual,initialised_depth,"
           "initialised_multimodal,tracked,mean_grey,render_mean_grey,depth_used,depth_gated,"
           "audited,audit_off_3px,audit_median_px,audit_max_px\n")
          .handle;
  std::fputs(Seconds(r.t).c_str(), csv);
  for (const filter::ModalityCounts* c : {&r.detected, &r.matched, &r.gated, &r.used,
                                          &r.initialised}) {
    std::fprintf(csv, ",%d,%d,%d", c->counts[0], c->counts[1], c->counts[2]);
  }
  std::fprintf(csv, ",%d,%.4f,%.4f,%d,%d,%d,%d,%.3f,%.3f\n", r.tracked_after, mean_grey,
               render_mean_grey, r.depth_used, r.depth_gated, audit.audited, audit.off,
               audit.median_px, audit.max_px);
}

void RunRecorder::RecordFlight(TimeNs t, const FlightReferencePoint& reference,
                               const AttitudeCommand& command,
                               const PositionControllerTrace& trace,
                               const Eigen::VectorXd& rotor_thrusts_N) {
  std::FILE* csv = Open(reference_csv_, "reference.csv",
                        "t_s,p_x,p_y,p_z,v_x,v_y,v_z,a_x,a_y,a_z,yaw\n")
                       .handle;
  std::fputs(Seconds(t).c_str(), csv);
  PrintVector(csv, reference.p_W, ",");
  PrintVector(csv, reference.v_W, ",");
  PrintVector(csv, reference.a_W, ",");
  std::fprintf(csv, ",%.9g\n", reference.yaw);

  const Eigen::Quaterniond q(Eigen::AngleAxisd(reference.yaw, Eigen::Vector3d::UnitZ()));
  PrintTumPose(Open(reference_tum_, "reference.tum", kTumHeader).handle, t, reference.p_W, q);

  std::string header =
      "t_s,roll_cmd,pitch_cmd,yaw_rate_cmd,thrust_N,u_roll,u_pitch,u_thrust,d_x,d_y,d_z";
  for (Eigen::Index i = 0; i < rotor_thrusts_N.size(); ++i) {
    header += ",rotor_" + std::to_string(i) + "_N";
  }
  header += "\n";
  std::FILE* cmd = Open(commands_csv_, "commands.csv", header.c_str()).handle;
  std::fputs(Seconds(t).c_str(), cmd);
  PrintVector(cmd, Eigen::Vector4d(command.roll, command.pitch, command.yaw_rate,
                                   command.thrust_N), ",");
  PrintVector(cmd, trace.u, ",");
  PrintVector(cmd, trace.disturbance_W, ",");
  PrintVector(cmd, rotor_thrusts_N, ",");
  std::fputc('\n', cmd);
}

void RunRecorder::WriteReport(const std::string& scenario_name, std::uint64_t seed,
                              const std::string& variant, const LoopSummary& s) const {
  nlohmann::ordered_json report;
  report["scenario"] = scenario_name;
  report["seed"] = seed;
  report["variant"] = variant;
  report["ticks"] = s.ticks;
  report["simulated_s"] = s.simulated_s;
  report["samples"] = s.samples;
  report["tracking_rms_m"] = s.tracking_rms_m;
  report["tracking_max_m"] = s.tracking_max_m;
  report["max_abs_roll_rad"] = s.max_abs_roll_rad;
  report["max_abs_pitch_rad"] = s.max_abs_pitch_rad;
  report["path_length_m"] = s.path_length_m;
  report["controller"] = {{"updates", s.controller.updates},
                          {"closed_form_solves", s.controller.closed_form_solves},
                          {"qp_solves", s.controller.qp_solves},
                          {"lqr_fallbacks", s.controller.lqr_fallbacks},
                          {"bound_active_updates", s.controller.bound_active_updates},
                          {"max_qp_iterations", s.controller.max_qp_iterations}};
  report["mixer_saturated_ticks"] = s.mixer_saturated_ticks;
  if (s.camera_frames > 0) {
    report["estimator"] = {{"camera_frames", s.camera_frames},
                           {"imu_samples", s.imu_samples},
                           {"diverged", s.diverged},
                           {"divergence_t_s", s.divergence_t_s},
                           {"divergence_reason", s.divergence_reason}};
  }
  WriteText("report.json", report.dump(2) + "\n");
}

}  // namespace dve
