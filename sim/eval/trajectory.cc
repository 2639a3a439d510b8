#include "sim/eval/trajectory.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace dve::eval {
namespace {

// Quaternions in files are written to 6-9 digits; anything further from unit norm than this is
// not a rotation that lost digits but a wrong column order or a corrupt row.
constexpr double kUnitNormTolerance = 1e-3;

std::vector<std::string> SplitFields(const std::string& line, char separator) {
  std::vector<std::string> fields;
  if (separator == ',') {
    std::stringstream stream(line);
    std::string field;
    while (std::getline(stream, field, ',')) fields.push_back(field);
  } else {
    std::istringstream stream(line);
    std::string field;
    while (stream >> field) fields.push_back(field);
  }
  return fields;
}

bool ParseNumber(const std::string& text, long double& value) {
  const char* begin = text.c_str();
  while (*begin == ' ' || *begin == '\t') ++begin;
  char* end = nullptr;
  errno = 0;
  value = std::strtold(begin, &end);
  while (end && (*end == ' ' || *end == '\t' || *end == '\r')) ++end;
  return end != begin && *end == '\0' && errno != ERANGE && std::isfinite(value);
}

bool IsBlankOrComment(const std::string& line) {
  for (const char c : line) {
    if (c == '#') return true;
    if (c != ' ' && c != '\t' && c != '\r') return false;
  }
  return true;
}

}  // namespace

TrajectoryFormat ParseTrajectoryFormat(const std::string& name) {
  if (name == "tum") return TrajectoryFormat::kTum;
  if (name == "euroc") return TrajectoryFormat::kEuroc;
  throw std::invalid_argument("unknown trajectory format '" + name + "' (use tum or euroc)");
}

Trajectory ReadTrajectory(const std::string& path, TrajectoryFormat format) {
  std::ifstream file(path);
  if (!file) throw std::runtime_error(path + ": cannot open the trajectory file");
  return ParseTrajectory(file, path, format);
}

Trajectory ParseTrajectory(std::istream& in, const std::string& source, TrajectoryFormat format) {
  const bool euroc = format == TrajectoryFormat::kEuroc;
  const std::size_t min_columns = 8;
  Trajectory trajectory;
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (IsBlankOrComment(line)) continue;
    const std::string where = source + ":" + std::to_string(line_number) + ": ";
    const std::vector<std::string> fields = SplitFields(line, euroc ? ',' : ' ');
    // TUM rows have exactly 8 numbers (as evo requires); EuRoC rows carry velocity and biases
    // after the pose, which are ignored.
    if (euroc ? fields.size() < min_columns : fields.size() != min_columns) {
      throw std::runtime_error(where + (euroc ? "EuRoC rows need at least 8 comma-separated"
                                              : "TUM rows need exactly 8 space-separated") +
                               " numbers, got " + std::to_string(fields.size()));
    }
    long double values[8];
    for (std::size_t i = 0; i < min_columns; ++i) {
      if (!ParseNumber(fields[i], values[i])) {
        throw std::runtime_error(where + "column " + std::to_string(i + 1) +
                                 " is not a finite number: '" + fields[i] + "'");
      }
    }
    // Parsed in long double for the timestamps' 19 digits; what does not fit the types it goes
    // into (int64 ns, double) is a corrupt row, not a pose at infinity.
    for (std::size_t i = 1; i < min_columns; ++i) {
      if (std::fabs(values[i]) > static_cast<long double>(std::numeric_limits<double>::max())) {
        throw std::runtime_error(where + "column " + std::to_string(i + 1) +
                                 " is out of range: '" + fields[i] + "'");
      }
    }
    const long double t_ns = euroc ? values[0] : values[0] * 1e9L;
    if (std::fabs(t_ns) >= 9.2e18L) {
      throw std::runtime_error(where + "timestamp out of range (beyond +-292 years in ns): '" +
                               fields[0] + "'");
    }
    StampedPose pose;
    pose.t = static_cast<TimeNs>(std::llround(t_ns));
    pose.p_WB = Eigen::Vector3d(double(values[1]), double(values[2]), double(values[3]));
    pose.q_WB = euroc ? Eigen::Quaterniond(double(values[4]), double(values[5]),
                                           double(values[6]), double(values[7]))
                      : Eigen::Quaterniond(double(values[7]), double(values[4]),
                                           double(values[5]), double(values[6]));
    const double norm = pose.q_WB.norm();
    if (std::fabs(norm - 1.0) > kUnitNormTolerance) {
      throw std::runtime_error(where + "quaternion norm is " + std::to_string(norm) +
                               ", not 1 (column order " +
                               (euroc ? "qw qx qy qz" : "qx qy qz qw") + " expected)");
    }
    pose.q_WB.normalize();
    // Repeated stamps occur in real ground truth (TUM fr2/desk has one); association picks
    // one of them. Going back in time is a corrupt or unsorted file.
    if (!trajectory.empty() && pose.t < trajectory.back().t) {
      throw std::runtime_error(where + "timestamps must not decrease");
    }
    trajectory.push_back(pose);
  }
  if (in.bad()) throw std::runtime_error(source + ": read error");
  if (trajectory.empty()) throw std::runtime_error(source + ": no poses in the file");
  return trajectory;
}

void WriteTumTrajectory(const Trajectory& trajectory, const std::string& path) {
  std::ofstream file(path);
  if (!file) throw std::runtime_error(path + ": cannot write the trajectory file");
  file << "# timestamp tx ty tz qx qy qz qw\n";
  char row[256];
  for (const StampedPose& pose : trajectory) {
    const long long seconds = pose.t / kNsPerSecond;
    const long long nanos = pose.t % kNsPerSecond;
    // Negative times keep their sign on the whole-second part only.
    const char* sign = (pose.t < 0 && seconds == 0) ? "-" : "";
    std::snprintf(row, sizeof row, "%s%lld.%09lld %.9g %.9g %.9g %.9g %.9g %.9g %.9g\n", sign,
                  seconds, std::llabs(nanos), pose.p_WB.x(), pose.p_WB.y(), pose.p_WB.z(),
                  pose.q_WB.x(), pose.q_WB.y(), pose.q_WB.z(), pose.q_WB.w());
    file << row;
  }
  if (!file) throw std::runtime_error(path + ": write error");
}

double PathLength(const Trajectory& trajectory) {
  double length = 0.0;
  for (std::size_t i = 1; i < trajectory.size(); ++i) {
    length += (trajectory[i].p_WB - trajectory[i - 1].p_WB).norm();
  }
  return length;
}

}  // namespace dve::eval
