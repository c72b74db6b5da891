// Motion deformation (paper §3.1): a locomotion segment bent by a small angle so that the
// planner has more paths to choose from, and the foot-slide quality measure that bounds it.
#pragma once

#include "modus/motion/foot_plants.hpp"
#include "modus/motion/motion.hpp"

namespace modus {

// Frames [first, last] of `source`, deformed by beta radians: in iteration i (i = 0, 1, ...)
// the root orientation of every frame from i to n-1-i turns by beta about +Y, and so does
// the root's position differential v_j = p_{j+1} - p_j; positions are rebuilt from the
// differentials. The first frame keeps its place (and turns by beta: placed by the original
// first frame's ground pose, the segment then ends beta further round, and bends on the way,
// as the paper's Figure 5 fan). beta = 0 gives the frames unchanged.
Motion deform_segment(const Motion& source, int first, int last, double beta);

struct DeformationQualityWeights {
  double heel = 0.5, toe = 0.5;
};

// The weighted sum, over both feet, of the averaged squared distances between the heel (and
// toe) positions of the original and the deformed motion (same length, same start): how far
// the feet drift from where the data put them. Square metres.
double deformation_quality(const Skeleton& skeleton, const FootJoints& feet, const Motion& original,
                           const Motion& deformed, const DeformationQualityWeights& weights = {});

}  // namespace modus
