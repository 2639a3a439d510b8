#pragma once

/// Folder names and CSV headers of the EuRoC/ASL layout, shared by its writer and reader.
namespace dve::dataset {

inline constexpr const char* kEurocRoot = "mav0";
inline constexpr const char* kEurocCamera = "cam0";
inline constexpr const char* kEurocDepth = "depth0";
inline constexpr const char* kEurocImu = "imu0";
inline constexpr const char* kEurocGroundTruth = "state_groundtruth_estimate0";

inline constexpr const char* kEurocImageHeader = "#timestamp [ns],filename";
inline constexpr const char* kEurocImuHeader =
    "#timestamp [ns],w_RS_S_x [rad s^-1],w_RS_S_y [rad s^-1],w_RS_S_z [rad s^-1],"
    "a_RS_S_x [m s^-2],a_RS_S_y [m s^-2],a_RS_S_z [m s^-2]";
inline constexpr const char* kEurocGroundTruthHeader =
    "#timestamp, p_RS_R_x [m], p_RS_R_y [m], p_RS_R_z [m], q_RS_w [], q_RS_x [], q_RS_y [], "
    "q_RS_z [], v_RS_R_x [m s^-1], v_RS_R_y [m s^-1], v_RS_R_z [m s^-1], "
    "b_w_RS_S_x [rad s^-1], b_w_RS_S_y [rad s^-1], b_w_RS_S_z [rad s^-1], "
    "b_a_RS_S_x [m s^-2], b_a_RS_S_y [m s^-2], b_a_RS_S_z [m s^-2]";

}  // namespace dve::dataset
