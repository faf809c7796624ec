#pragma once
/// @file
/// Relocalisation of a kidnapped head from landmarks alone (paper Sec. 4.5):
/// the closed-form pose that aligns the observed landmarks (head frame) with
/// the map's (world frame), and the search over label-consistent assignments
/// that picks it.
///
/// For matched pairs i (observed centre a_i, normal m_i; map centre b_i,
/// normal n_i) the rotation minimises
///   sum_i |R (a_i - a_bar) - (b_i - b_bar)|^2 + w_n sum_i |R m_i - n_i|^2
/// (Kabsch / Horn: H = sum of the weighted outer products (a - a_bar)(b - b_bar)^T
/// and w_n m n^T, H = U S V^T, R = V diag(1, 1, det(V U^T)) U^T), and
/// t = b_bar - R a_bar. The normals fix the rotation about the line through
/// two centres, so two landmarks suffice.

#include "horopter/cga/motor.hpp"
#include "horopter/slam/landmark_model.hpp"

#include <optional>
#include <vector>

namespace horopter::slam {

struct RelocalisationOptions {
  int min_landmarks = 2;           ///< matched pairs needed for a fix
  double max_centre_residual = 0.15;  ///< m: every matched centre within this of the map's after the fit
  double max_normal_residual = 0.1;   ///< rad: every matched normal within this of the map's after the fit
  double normal_weight = 1.0;      ///< w_n (m^2): the normals' weight against the centred centres'
  long max_hypotheses = 200000;    ///< assignments tried at most (the search stops there)
  /// Optional upright prior (gravity): fits that tilt head_up more than
  /// max_tilt away from world_up are refused. Two same-label landmarks that
  /// share a normal fit both assignments exactly (the second is the first
  /// turned 180 degrees about that normal: an upside-down head); without a
  /// prior such a fix is flagged ambiguous.
  std::optional<Vec3> world_up;
  Vec3 head_up = -Vec3::UnitY();   ///< the head frame's up (y points down)
  double max_tilt = 0.5;           ///< rad
  /// Another passing fit with as many pairs whose pose differs by more than
  /// this (m, or rad of rotation) makes the result ambiguous.
  double ambiguity_distance = 0.1;
};

struct Relocalisation {
  cga::Motord world_T_head;
  /// Per observation: the id of the map landmark it was matched to, -1 if unmatched.
  std::vector<int> landmark_ids;
  int matched = 0;
  double rms_centre = 0;          ///< m, of the matched centres after the fit
  double max_normal_residual = 0; ///< rad
  long hypotheses = 0;            ///< assignments tried
  /// Another assignment with as many pairs also passed, at a pose more than
  /// ambiguity_distance away: do not trust the fix without more landmarks or a prior.
  bool ambiguous = false;
};

/// world_T_head (rotation R, translation t as in the file comment) of the
/// pairs; also the residuals. Throws InvalidArgument for fewer than 2 pairs,
/// sizes that differ, non-finite input, or a degenerate configuration (the
/// centred centres and normals do not fix the rotation).
Relocalisation align_landmarks(const std::vector<Vec3>& centres_head, const std::vector<Vec3>& normals_head,
                               const std::vector<Vec3>& centres_world, const std::vector<Vec3>& normals_world,
                               double normal_weight = 1.0);

/// The kidnapped head's pose from landmarks alone: every assignment of the
/// observations to map landmarks of the same label (each used once, an
/// observation may stay unmatched) with at least min_landmarks pairs is
/// aligned (align_landmarks); fits whose residuals pass the options' bounds
/// compete, the one with the most pairs and then the smallest centre RMS
/// wins. nullopt when none passes. Observations are checked as the filter
/// checks them (validate_landmark_observation; InvalidArgument).
std::optional<Relocalisation> relocalise(const std::vector<MapLandmark>& map,
                                         const std::vector<LandmarkObservation>& observations,
                                         const RelocalisationOptions& options = {});

}  // namespace horopter::slam
