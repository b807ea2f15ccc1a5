#include "vtr/io/ground_truth_frame.hpp"

#include "vtr/io/kitti_raw_dataset.hpp"

namespace vtr::io {

std::optional<GroundTruth> inFrameOf(const GroundTruth& truth, const GroundTruth& reference,
                                     std::string* why) {
  if (truth.frame == TruthFrame::kShared && reference.frame == TruthFrame::kShared) return truth;
  if (truth.frame == TruthFrame::kGeodetic && reference.frame == TruthFrame::kGeodetic &&
      truth.geodetic && reference.geodetic) {
    GroundTruth out = truth;
    out.geodetic->origin = reference.geodetic->origin;
    out.T_w_c.assign(truth.geodetic->fixes.size(), std::nullopt);
    for (std::size_t i = 0; i < truth.geodetic->fixes.size(); ++i)
      if (const auto& fix = truth.geodetic->fixes[i])
        out.T_w_c[i] = oxtsPose(*fix, reference.geodetic->origin) * truth.geodetic->T_body_c;
    out.source += ", in the frame of the other recording's first fix";
    return out;
  }
  if (why) {
    const bool own =
        truth.frame == TruthFrame::kOwnStart || reference.frame == TruthFrame::kOwnStart;
    *why = own ? "a ground truth relative to its own recording's start (" +
                     (truth.frame == TruthFrame::kOwnStart ? truth.source : reference.source) +
                     ") cannot be put in another recording's frame"
               : "the two recordings' ground truths are in frames of different kinds (" +
                     truth.source + "; " + reference.source + ")";
  }
  return std::nullopt;
}

}  // namespace vtr::io
