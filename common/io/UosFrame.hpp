#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

/// The 3DTK ("uos") frame conventions, shared by the uos reader and writer.
///
/// 3DTK stores lengths in centimetres in a left-handed frame: x right, y up, z forward.
/// Ours is right-handed in metres: x forward, y left, z up. A point converts as
///   p_ours = C * p_uos / 100,  C = [[0,0,1],[-1,0,0],[0,1,0]]   (det C = -1, a reflection),
/// and a rigid transform T_uos = [R_uos | t_uos] (mapping one 3DTK frame into another) as
///   R_ours = C R_uos C^T,  t_ours = C t_uos / 100,
/// which is again a proper rotation because the reflection appears twice.
namespace ariadne::io {

/// Centimetres per metre: 3DTK lengths are in cm.
inline constexpr double kUosCentimetresPerMetre = 100.0;

/// The axis change C with p_ours = C * p_uos (before the cm -> m scale).
Eigen::Matrix3d UosToOursAxes();

/// A 3DTK point (cm, left-handed y-up) in our frame (m, right-handed z-up).
Eigen::Vector3d UosPointToOurs(const Eigen::Vector3d& p_uos_cm);

/// One of our points (m) in the 3DTK frame (cm).
Eigen::Vector3d OursPointToUos(const Eigen::Vector3d& p_ours_m);

/// A 3DTK homogeneous transform (cm) as our isometry (m).
Eigen::Isometry3d UosTransformToOurs(const Eigen::Matrix4d& T_uos_cm);

/// Our isometry (m) as a 3DTK homogeneous transform (cm).
Eigen::Matrix4d OursTransformToUos(const Eigen::Isometry3d& T_ours_m);

/// 3DTK's EulerToMatrix4 (include/slam6d/globals.icc): R = Rx(theta_x) Ry(theta_y) Rz(theta_z)
/// in the 3DTK frame, angles in radians, translation in cm. Returns the 4x4 matrix.
Eigen::Matrix4d EulerToMatrix4(const Eigen::Vector3d& t_uos_cm,
                               const Eigen::Vector3d& theta_uos_rad);

/// A pose as 3DTK's .pose file holds it: translation (cm) and Euler angles (rad here; the file
/// stores degrees), both in the 3DTK frame.
struct UosEuler {
    Eigen::Vector3d t_cm = Eigen::Vector3d::Zero();
    Eigen::Vector3d theta_rad = Eigen::Vector3d::Zero();
};

/// Inverse of EulerToMatrix4: the angles with |theta_y| <= pi/2 (at theta_y = +-pi/2, gimbal
/// lock, theta_x is set to 0). The matrix must be rigid.
UosEuler Matrix4ToEuler(const Eigen::Matrix4d& T_uos_cm);

/// A .pose file's content (cm, degrees) as our isometry T_world_scan (m).
Eigen::Isometry3d UosPoseToOurs(const Eigen::Vector3d& t_uos_cm,
                                const Eigen::Vector3d& theta_uos_deg);

/// Our T_world_scan as a .pose file's content: {t in cm, theta in DEGREES}.
UosEuler OursToUosPoseDeg(const Eigen::Isometry3d& T_world_scan);

/// A .frames line's 16 numbers (column-major, OpenGL order; translation in elements 12..14) as
/// a 4x4 matrix in the 3DTK frame (cm).
Eigen::Matrix4d FromColumnMajor(const std::array<double, 16>& values);

/// A 4x4 matrix as the 16 column-major numbers of a .frames line.
std::array<double, 16> ToColumnMajor(const Eigen::Matrix4d& T);

}  // namespace ariadne::io
