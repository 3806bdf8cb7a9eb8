// The largest connected surface of a filtered depth image. Real scenes can hold other
// surfaces inside the tracking range besides the hand and its forearm (on the SR300
// frames, an object near the camera at the image border, 230-370 mm away): they pull the
// hand blob's centroid and principal axis, and with them the first frame's rest-pose
// hypotheses and forearm cut, off the hand. Keeping only the largest connected region
// assumes the hand with its forearm is the largest thing in range, and is one continuous
// surface: a hand whose fingers are cut off from the palm by holes in the depth falls
// apart into pieces (so does the tracker's own model painted as separate spheres, as in
// the unit tests' scenes, which is why this is not tested on them).
#pragma once

#include "tracker/depth_image.h"

namespace handtrack {

// Invalidates (sets to 0) every valid pixel outside the largest 4-connected region, two
// neighbouring valid pixels being connected when their depths differ by less than
// max_step_mm. Ties go to the region met first in row-major order. Deterministic; O(pixels).
void KeepLargestComponent(DepthImage& filtered, double max_step_mm);

}  // namespace handtrack
