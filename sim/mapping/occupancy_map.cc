#include "sim/mapping/occupancy_map.h"

#include <fcntl.h>
#include <octomap/OcTree.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "sim/output/atomic_file.h"

namespace dve::mapping {
namespace {

// Debian's liboctomap is built with its debug output on: serialising prints " done." to C's
// stderr (fd 2, not std::cerr). A run's terminal is the user's, so both standard descriptors
// point at /dev/null for the call (a run has one thread); a failed write is still reported:
// WriteBinary throws.
class OctomapChatterSilenced {
 public:
  OctomapChatterSilenced() {
    std::cout.flush();
    std::cerr.flush();
    std::fflush(nullptr);
    const int null_fd = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
    if (null_fd < 0) return;  // nothing to silence with: the chatter stays
    for (const int fd : {STDOUT_FILENO, STDERR_FILENO}) {
      saved_[fd] = ::dup(fd);
      if (saved_[fd] >= 0) ::dup2(null_fd, fd);
    }
    ::close(null_fd);
  }
  ~OctomapChatterSilenced() {
    std::fflush(nullptr);
    for (const int fd : {STDOUT_FILENO, STDERR_FILENO}) {
      if (saved_[fd] < 0) continue;
      ::dup2(saved_[fd], fd);
      ::close(saved_[fd]);
    }
  }
  OctomapChatterSilenced(const OctomapChatterSilenced&) = delete;
  OctomapChatterSilenced& operator=(const OctomapChatterSilenced&) = delete;

 private:
  int saved_[3] = {-1, -1, -1};  // indexed by descriptor
};

// An OctoMap key as one sortable integer (three 16-bit indices).
std::uint64_t Packed(const octomap::OcTreeKey& key) {
  return std::uint64_t{key[0]} | std::uint64_t{key[1]} << 16 | std::uint64_t{key[2]} << 32;
}

octomap::OcTreeKey Unpacked(std::uint64_t packed) {
  return octomap::OcTreeKey(static_cast<octomap::key_type>(packed & 0xffff),
                            static_cast<octomap::key_type>(packed >> 16 & 0xffff),
                            static_cast<octomap::key_type>(packed >> 32 & 0xffff));
}

}  // namespace

OccupancyMap::OccupancyMap(double voxel_m, double max_range_m)
    : voxel_m_(voxel_m), max_range_m_(max_range_m) {
  if (!(voxel_m > 0.0) || !(max_range_m > 0.0)) {
    throw std::invalid_argument("OccupancyMap: voxel size and maximum range must be > 0, got " +
                                std::to_string(voxel_m) + " m and " +
                                std::to_string(max_range_m) + " m");
  }
  tree_ = std::make_unique<octomap::OcTree>(voxel_m);
}

OccupancyMap::~OccupancyMap() = default;
OccupancyMap::OccupancyMap(OccupancyMap&&) noexcept = default;
OccupancyMap& OccupancyMap::operator=(OccupancyMap&&) noexcept = default;

int OccupancyMap::PixelStep(const CameraIntrinsics& intrinsics) const {
  const double focal_px = std::min(intrinsics.fx, intrinsics.fy);
  return std::max(1, static_cast<int>(std::floor(voxel_m_ * focal_px / max_range_m_)));
}

void OccupancyMap::InsertDepth(const cv::Mat& depth_m, const CameraIntrinsics& intrinsics,
                               const Eigen::Isometry3d& X_WC) {
  if (depth_m.type() != CV_32FC1 || depth_m.cols != intrinsics.width_px ||
      depth_m.rows != intrinsics.height_px) {
    throw std::invalid_argument(
        "OccupancyMap::InsertDepth: depth must be CV_32FC1 of " +
        std::to_string(intrinsics.width_px) + " x " + std::to_string(intrinsics.height_px) +
        " px, got type " + std::to_string(depth_m.type()) + " of " +
        std::to_string(depth_m.cols) + " x " + std::to_string(depth_m.rows));
  }
  const int step = PixelStep(intrinsics);
  std::vector<std::uint64_t> hit_voxels;
  hit_voxels.reserve(static_cast<std::size_t>(depth_m.rows / step + 1) *
                     static_cast<std::size_t>(depth_m.cols / step + 1));
  for (int v = 0; v < depth_m.rows; v += step) {
    const float* row = depth_m.ptr<float>(v);
    for (int u = 0; u < depth_m.cols; u += step) {
      const double z = row[u];
      if (!(z > 0.0) || z > max_range_m_) continue;
      const Eigen::Vector3d p_W = X_WC * intrinsics.Unproject(u, v, z);
      octomap::OcTreeKey key;
      if (tree_->coordToKeyChecked(p_W.x(), p_W.y(), p_W.z(), key)) {
        hit_voxels.push_back(Packed(key));
      }
    }
  }
  std::sort(hit_voxels.begin(), hit_voxels.end());
  hit_voxels.erase(std::unique(hit_voxels.begin(), hit_voxels.end()), hit_voxels.end());
  for (const std::uint64_t voxel : hit_voxels) {
    tree_->updateNode(Unpacked(voxel), true, /*lazy_eval=*/true);
  }
  ++images_;
}

std::vector<Eigen::Vector3d> OccupancyMap::OccupiedCentres_W() const {
  std::vector<Eigen::Vector3d> centres;
  for (auto leaf = tree_->begin_leafs(), end = tree_->end_leafs(); leaf != end; ++leaf) {
    if (!tree_->isNodeOccupied(*leaf)) continue;
    // Leaves are at full depth: nothing is pruned while updates are lazy.
    const octomap::point3d c = leaf.getCoordinate();
    centres.emplace_back(c.x(), c.y(), c.z());
  }
  return centres;
}

void OccupancyMap::WriteBinary(const std::string& path) const {
  // The lazy updates left inner nodes stale; the file stores them, so settle them first. This
  // changes no leaf, hence no observable state.
  tree_->updateInnerOccupancy();
  std::ostringstream bytes;
  bool written = false;
  {
    const OctomapChatterSilenced quiet;
    written = tree_->writeBinaryConst(bytes);
  }
  if (!written) {
    throw std::runtime_error(path + ": OctoMap could not serialise the map");
  }
  WriteFileAtomically(path, bytes.str());
}

}  // namespace dve::mapping
