#include "vtr/eval/reconstruction.hpp"

#include <stdexcept>
#include <string>

namespace vtr::eval {

Reconstruction compareReconstruction(const std::vector<ChainPair>& pairs) {
  if (pairs.size() < 2)
    throw std::invalid_argument("reconstruction: need at least 2 poses, got " +
                                std::to_string(pairs.size()));
  const geometry::Transform T_w_v0 = pairs.front().T_w_v_true;
  const geometry::Transform T_v0_est_inv = pairs.front().T_v0_v_est.inverse();
  Reconstruction r;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const geometry::Vec3 est = (T_w_v0 * T_v0_est_inv * pairs[k].T_v0_v_est).translation();
    const geometry::Vec3 truth = pairs[k].T_w_v_true.translation();
    if (k > 0) r.length_m += (truth - r.p_w_true.back()).norm();
    r.p_w_est.push_back(est);
    r.p_w_true.push_back(truth);
    r.distance_m.push_back(r.length_m);
    r.error_m.push_back((est - truth).norm());
  }
  r.final_error_m = r.error_m.back();
  r.final_error_percent = r.length_m > 0.0 ? 100.0 * r.final_error_m / r.length_m : 0.0;
  r.final_height_error_m = r.p_w_est.back().z() - r.p_w_true.back().z();
  return r;
}

}  // namespace vtr::eval
