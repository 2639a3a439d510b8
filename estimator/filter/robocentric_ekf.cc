#include "estimator/filter/robocentric_ekf.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>

#include "estimator/core/so3.h"
#include "estimator/filter/bearing.h"
#include "estimator/filter/consensus.h"

namespace dve::filter {
namespace {

constexpr double kDegToRad = M_PI / 180.0;

CameraMount MountFromConfig(const FilterExtrinsicsConfig& e) {
  CameraMount mount;
  const Eigen::Vector3d rpy = e.rpy_IC_deg * kDegToRad;
  mount.R_IC = so3::FromRollPitchYaw(rpy[0], rpy[1], rpy[2]).toRotationMatrix();
  mount.p_IC = e.p_IC_m;
  return mount;
}

const FilterConfig& Validated(const FilterConfig& config) {
  config.Validate();
  return config;
}

bool InsideImage(const Eigen::Vector2d& uv, const CameraIntrinsics& k, double margin) {
  return uv.x() >= margin - 0.5 && uv.y() >= margin - 0.5 &&
         uv.x() <= k.width_px - 0.5 - margin && uv.y() <= k.height_px - 0.5 - margin;
}

}  // namespace

RobocentricEkf::RobocentricEkf(const FilterConfig& config)
    : config_(Validated(config)),
      mount_(MountFromConfig(config.extrinsics)),
      state_(config.features.max_features) {}

void RobocentricEkf::Initialize(const NavState& nav,
                                const Eigen::Matrix<double, kNavDim, kNavDim>& nav_covariance) {
  state_ = FilterState(config_.features.max_features);
  state_.nav = nav;
  state_.covariance.topLeftCorner<kNavDim, kNavDim>() =
      0.5 * (nav_covariance + nav_covariance.transpose());
  latest_w_I_.setZero();
  initialized_ = true;
  divergence_ = Divergence{};
  gating_failure_streak_ = 0;
}

void RobocentricEkf::Propagate(TimeNs t, const ImuInterval& imu) {
  if (!initialized_ || divergence_.diverged || !(imu.dt > 0.0)) return;
  latest_w_I_ = imu.w_m - state_.nav.b_g;
  filter::Propagate(imu, mount_, config_, state_, propagation_workspace_);
  CheckHealth(t, false);
}

CameraMotion RobocentricEkf::CurrentCameraMotion() const {
  CameraMotion motion;
  const Eigen::Matrix3d R_CI = mount_.R_IC.transpose();
  motion.v_C = R_CI * (state_.nav.v_I + latest_w_I_.cross(mount_.p_IC));
  motion.w_C = R_CI * latest_w_I_;
  motion.row_readout_s = config_.shutter.row_readout_s;
  motion.exposure_s = config_.shutter.exposure_s;
  return motion;
}

void RobocentricEkf::DropSlot(int slot) {
  FeatureSlot& s = state_.slots[slot];
  s.active = false;
  s.misses = 0;
  const int r = FeatureIndex(slot);
  state_.covariance.middleRows<3>(r).setZero();
  state_.covariance.middleCols<3>(r).setZero();
}

FrameReport RobocentricEkf::Update(TimeNs t, const FeatureList& detections,
                                   const CameraIntrinsics& intrinsics, FeatureSearch* search) {
  FrameReport report;
  report.t = t;
  for (const Feature& d : detections) ++report.detected[d.modality];
  report.tracked_before = state_.ActiveCount();
  if (!initialized_ || divergence_.diverged) {
    report.tracked_after = report.tracked_before;
    return report;
  }

  const FilterFeatureConfig& fc = config_.features;
  std::vector<bool> taken(detections.size(), false);
  double chi2_sum = 0.0;
  int matched_total = 0;
  const CameraMotion camera_motion = CurrentCameraMotion();
  // Slots in update order, and the matches agreed on before it (consensus_chi2).
  std::vector<int> order(state_.max_features());
  std::iota(order.begin(), order.end(), 0);
  std::vector<std::optional<Feature>> agreed(state_.max_features());
  if (fc.consensus_chi2 > 0.0 && search != nullptr) {
    order = AgreedFirst(intrinsics, camera_motion, *search, agreed);
  }

  for (const int i : order) {
    FeatureSlot& slot = state_.slots[i];
    if (!slot.active) continue;
    ++slot.age_frames;
    const double pixel_var = fc.PixelVariance(slot.modality);
    const CameraMotion motion = camera_motion.SeenBy(slot.modality);
    const FeaturePrediction prediction = PredictFeature(state_, i, intrinsics, pixel_var, motion);
    if (!prediction.valid || !InsideImage(prediction.uv_px, intrinsics, fc.image_margin_px)) {
      DropSlot(i);
      ++report.lost;
      continue;
    }
    // The match and the modality it counts under: a guided match keeps the slot's.
    std::optional<Feature> match;
    FeatureModality modality = slot.modality;
    int detection_index = -1;
    const SearchQuery query = MakeSearchQuery(prediction, slot, fc);
    if (agreed[i]) {
      match = std::move(agreed[i]);
    } else if (search != nullptr) {
      match = search->Search(query);
    } else {
      const int j = SearchDetection(query, detections, taken);
      if (j >= 0) {
        detection_index = j;
        match = detections[j];
        modality = match->modality;
      }
    }
    if (!match) {
      ++slot.misses;
      continue;
    }
    ++report.matched[modality];
    ++matched_total;
    // An ambiguous match (one that slides along an edge) says little along its spread.
    FeaturePrediction measured = prediction;
    measured.S += match->match_spread_px2;
    const double chi2 = InnovationChi2(measured, match->uv_px);
    if (!(chi2 <= fc.gate_chi2)) {
      ++report.gated[modality];
      ++slot.misses;
      continue;
    }
    if (detection_index >= 0) taken[detection_index] = true;
    // Huber: beyond huber_sigma standard deviations the pixel noise grows with the innovation,
    // so a match that is only roughly right cannot pull the state as hard as a good one.
    const double huber2 = fc.huber_sigma * fc.huber_sigma;
    if (fc.huber_sigma > 0.0 && chi2 > huber2) {
      FeaturePrediction robust =
          PredictFeature(state_, i, intrinsics, pixel_var * std::sqrt(chi2 / huber2), motion);
      robust.S += match->match_spread_px2;
      ApplyPixelUpdate(i, robust, match->uv_px, state_, update_workspace_);
    } else {
      ApplyPixelUpdate(i, measured, match->uv_px, state_, update_workspace_);
    }
    ++report.used[modality];
    chi2_sum += chi2;
    UpdateDepth(i, *match, report);
    slot.misses = 0;
    if (!fc.keep_first_descriptor) {
      slot.descriptor = match->descriptor;
      slot.descriptor_angle_rad = match->angle_rad;
      slot.depth_template = match->depth_template;
    }
  }
  Eigen::MatrixXd& P = state_.covariance;
  P = 0.5 * (P + P.transpose()).eval();

  // Drop features missed too often or whose inverse depth left the physical range.
  for (int i = 0; i < state_.max_features(); ++i) {
    FeatureSlot& slot = state_.slots[i];
    if (!slot.active) continue;
    const bool expired = fc.max_depth_feature_age_frames > 0 &&
                         slot.modality == FeatureModality::kDepth &&
                         slot.age_frames >= fc.max_depth_feature_age_frames;
    if (slot.misses > fc.max_misses || !(slot.x[2] > 0.0) || expired) {
      DropSlot(i);
      ++report.lost;
    }
  }
  AddNewFeatures(detections, taken, intrinsics, camera_motion, search, report);

  report.tracked_after = state_.ActiveCount();
  const int used_total = report.used.Total();
  report.mean_used_chi2 = used_total > 0 ? chi2_sum / used_total : 0.0;
  gating_failure_streak_ = (matched_total > 0 && used_total == 0) ? gating_failure_streak_ + 1 : 0;
  CheckHealth(t, true);
  return report;
}

std::vector<int> RobocentricEkf::AgreedFirst(const CameraIntrinsics& intrinsics,
                                             const CameraMotion& camera_motion,
                                             FeatureSearch& search,
                                             std::vector<std::optional<Feature>>& agreed) const {
  const FilterFeatureConfig& fc = config_.features;
  std::vector<SlotMatch> matches;
  std::vector<Feature> found;
  for (int i = 0; i < state_.max_features(); ++i) {
    const FeatureSlot& slot = state_.slots[i];
    if (!slot.active) continue;
    FeaturePrediction prediction =
        PredictFeature(state_, i, intrinsics, fc.PixelVariance(slot.modality),
                       camera_motion.SeenBy(slot.modality));
    if (!prediction.valid || !InsideImage(prediction.uv_px, intrinsics, fc.image_margin_px)) {
      continue;
    }
    std::optional<Feature> match = search.Search(MakeSearchQuery(prediction, slot, fc));
    if (!match) continue;
    prediction.S += match->match_spread_px2;
    matches.push_back({i, prediction, match->uv_px});
    found.push_back(std::move(*match));
  }
  std::vector<int> order;
  std::vector<bool> first(state_.max_features(), false);
  for (const int k : AgreeingMatches(state_, matches, fc.consensus_chi2, fc.gate_chi2)) {
    const int slot = matches[k].slot;
    agreed[slot] = std::move(found[k]);
    first[slot] = true;
    order.push_back(slot);
  }
  for (int i = 0; i < state_.max_features(); ++i) {
    if (!first[i]) order.push_back(i);
  }
  return order;
}

void RobocentricEkf::UpdateDepth(int slot_index, const Feature& match, FrameReport& report) {
  const FilterDepthConfig& dc = config_.depth;
  const double depth_m = match.depth_m;
  if (!dc.update || !(depth_m >= dc.min_depth_m && depth_m <= dc.max_depth_m)) return;
  const DepthPrediction prediction = PredictDepth(state_.slots[slot_index]);
  if (!(prediction.z_m > 0.0)) return;
  // D435 sigma_z at the measured depth.
  const double sigma = dc.stereo().DepthSigma(depth_m) +
                       dc.ExtraDepthSigma(match.depth_edge_step_m, false);
  const double chi2 =
      ApplySlotScalarUpdate(slot_index, prediction.d_feature, depth_m - prediction.z_m,
                            sigma * sigma, dc.update_gate_chi2, state_, update_workspace_);
  if (chi2 <= dc.update_gate_chi2) {
    ++report.depth_used;
  } else {
    ++report.depth_gated;
  }
}

void RobocentricEkf::AddNewFeatures(const FeatureList& detections, const std::vector<bool>& taken,
                                    const CameraIntrinsics& intrinsics, const CameraMotion& motion,
                                    FeatureSearch* search, FrameReport& report) {
  const FilterFeatureConfig& fc = config_.features;
  const FilterDepthConfig& dc = config_.depth;
  std::vector<int> free_slots;
  for (int i = 0; i < state_.max_features(); ++i) {
    if (!state_.slots[i].active) free_slots.push_back(i);
  }
  if (free_slots.empty()) return;

  // Pixels to keep away from: the predicted pixels of tracked features, then each new one.
  std::vector<Eigen::Vector2d> occupied;
  for (int i = 0; i < state_.max_features(); ++i) {
    const FeatureSlot& s = state_.slots[i];
    if (!s.active) continue;
    const PixelPrediction p = ProjectBearing(intrinsics, s.x[0], s.x[1]);
    if (p.valid) occupied.push_back(p.uv_px);
  }
  // Candidates by score, best first; the front end's order breaks ties.
  std::vector<int> order(detections.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return detections[a].score > detections[b].score;
  });
  // The depth-less prior: the median rho of well-converged tracked features, else the config's.
  double prior_rho = dc.prior_inverse_depth, prior_rho_sigma = dc.prior_inverse_depth_sigma;
  if (dc.median_max_relative_sigma > 0.0) {
    std::vector<double> converged;
    for (int i = 0; i < state_.max_features(); ++i) {
      const FeatureSlot& s = state_.slots[i];
      const double var = state_.covariance(FeatureIndex(i) + 2, FeatureIndex(i) + 2);
      if (s.active && std::sqrt(var) < dc.median_max_relative_sigma * s.x[2]) {
        converged.push_back(s.x[2]);
      }
    }
    if (converged.size() >= 3) {
      std::nth_element(converged.begin(), converged.begin() + converged.size() / 2,
                       converged.end());
      prior_rho = converged[converged.size() / 2];
      prior_rho_sigma = std::sqrt(0.5) * prior_rho;
    }
  }
  const double min_d2 = fc.min_spacing_px * fc.min_spacing_px;
  std::size_t next_free = 0;
  for (const int j : order) {
    if (next_free == free_slots.size()) break;
    if (taken[j]) continue;
    const Eigen::Vector2d& uv = detections[j].uv_px;
    if (!InsideImage(uv, intrinsics, fc.image_margin_px)) continue;
    const bool crowded = std::any_of(occupied.begin(), occupied.end(), [&](const auto& o) {
      return (o - uv).squaredNorm() < min_d2;
    });
    if (crowded) continue;
    const Feature d = search != nullptr ? search->DescribeKeypoint(detections[j]) : detections[j];

    const int slot_index = free_slots[next_free++];
    FeatureSlot& slot = state_.slots[slot_index];
    const BearingFromPixel bearing = UnprojectPixel(intrinsics, d.uv_px);
    const double mu_z = std::cos(bearing.angles[0]) * std::cos(bearing.angles[1]);
    const bool has_depth = d.depth_m >= dc.min_depth_m && d.depth_m <= dc.max_depth_m;
    double rho, rho_sigma;
    if (has_depth) {
      // rho = 1 / distance = mu_z / z, and the D435's 1/z noise is the same at every depth;
      // a further sigma_z adds sigma_z / z^2 to it.
      rho = mu_z / d.depth_m;
      const double extra_sigma_z = dc.ExtraDepthSigma(d.depth_edge_step_m, true);
      rho_sigma =
          mu_z * (dc.stereo().InverseDepthSigma() + extra_sigma_z / (d.depth_m * d.depth_m));
    } else {
      rho = prior_rho;
      rho_sigma = prior_rho_sigma;
    }
    slot.active = true;
    // Seen at its row's time; the state holds it at the frame's.
    slot.x = FeatureAtFrameTime({bearing.angles[0], bearing.angles[1], rho}, d.uv_px, intrinsics,
                                motion.SeenBy(d.modality));
    slot.descriptor = d.descriptor;
    slot.descriptor_angle_rad = d.angle_rad;
    slot.depth_template = d.depth_template;
    slot.modality = d.modality;
    slot.depth_initialised = has_depth;
    slot.misses = 0;
    slot.age_frames = 0;
    slot.id = next_feature_id_++;
    // A new robot-centric feature is a function of this frame's measurement only, so it is
    // uncorrelated with the rest of the state.
    const int r = FeatureIndex(slot_index);
    Eigen::MatrixXd& P = state_.covariance;
    P.middleRows<3>(r).setZero();
    P.middleCols<3>(r).setZero();
    P.block<2, 2>(r, r) =
        fc.PixelVariance(d.modality) * bearing.d_pixel * bearing.d_pixel.transpose();
    P(r + 2, r + 2) = rho_sigma * rho_sigma;
    occupied.push_back(d.uv_px);
    ++report.initialised[d.modality];
    report.depth_initialised += has_depth ? 1 : 0;
  }
}

void RobocentricEkf::Diverge(TimeNs t, const std::string& reason) {
  if (divergence_.diverged) return;
  divergence_.diverged = true;
  divergence_.t = t;
  divergence_.reason = reason;
}

void RobocentricEkf::CheckHealth(TimeNs t, bool full) {
  const NavState& nav = state_.nav;
  const Eigen::MatrixXd& P = state_.covariance;
  const bool nav_finite = nav.p_WI.allFinite() && nav.q_WI.coeffs().allFinite() &&
                          nav.v_I.allFinite() && nav.b_g.allFinite() && nav.b_a.allFinite();
  if (!nav_finite || !P.diagonal().allFinite()) return Diverge(t, "non-finite state");
  for (int k = 0; k < kNavDim; ++k) {
    if (!(P(k, k) > 0.0)) return Diverge(t, "covariance not positive definite");
  }
  const FilterHealthConfig& hc = config_.health;
  if (nav.v_I.norm() > hc.max_speed) return Diverge(t, "implausible speed");
  const double v_sigma = std::sqrt(P.block<3, 3>(kVel, kVel).trace());
  if (v_sigma > hc.max_velocity_sigma) return Diverge(t, "velocity uncertainty exploded");
  const Eigen::Matrix3d R = nav.q_WI.toRotationMatrix();
  const Eigen::Matrix3d att_W = R * P.block<3, 3>(kAtt, kAtt) * R.transpose();
  if (std::sqrt(std::max(att_W(0, 0), att_W(1, 1))) > hc.max_roll_pitch_sigma) {
    return Diverge(t, "roll/pitch uncertainty exploded");
  }
  if (!full) return;
  if (!P.allFinite()) return Diverge(t, "non-finite covariance");
  for (const FeatureSlot& s : state_.slots) {
    if (s.active && !s.x.allFinite()) return Diverge(t, "non-finite state");
  }
  // Positive definiteness of the active part.
  std::vector<int> index;
  for (int k = 0; k < kNavDim; ++k) index.push_back(k);
  for (int i = 0; i < state_.max_features(); ++i) {
    if (!state_.slots[i].active) continue;
    for (int k = 0; k < 3; ++k) index.push_back(FeatureIndex(i) + k);
  }
  const int m = static_cast<int>(index.size());
  Eigen::MatrixXd active(m, m);
  for (int c = 0; c < m; ++c) {
    for (int r = 0; r < m; ++r) active(r, c) = P(index[r], index[c]);
  }
  if (active.llt().info() != Eigen::Success) {
    return Diverge(t, "covariance not positive definite");
  }
  if (gating_failure_streak_ >= hc.max_gating_failure_frames) {
    return Diverge(t, "every match gated for " + std::to_string(gating_failure_streak_) +
                          " frames in a row");
  }
}

}  // namespace dve::filter
