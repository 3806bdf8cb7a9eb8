// Silhouettes: the model's projection (the union of its Gaussians' projected 1-sigma
// disks) against the data's (the valid pixels of a filtered depth image).
#pragma once

#include <cstdint>
#include <vector>

#include "tracker/hand_model.h"
#include "tracker/preprocess.h"

namespace handtrack {

// Row-major masks, 1 = inside.
std::vector<uint8_t> ModelSilhouette(const HandModel& model, const HandPose& theta,
                                     const CameraIntrinsics& camera);
std::vector<uint8_t> DataSilhouette(const DepthImage& filtered);

// The bounding box of ModelSilhouette's disks (each disk's box, clipped to the image),
// without drawing them; empty when none is in front of the camera or all lie outside.
PixelBox ModelSilhouetteBox(const HandModel& model, const HandPose& theta,
                            const CameraIntrinsics& camera);

// SilhouetteIoU(ModelSilhouette(model, theta, camera), data), the same value, drawing the
// model only in its box (what the tracker asks each frame). Throws std::invalid_argument
// when `data` is not a mask of the camera's image.
double ModelSilhouetteIoU(const HandModel& model, const HandPose& theta,
                          const CameraIntrinsics& camera, const std::vector<uint8_t>& data);

// Intersection over union of two masks of the same size; 0 when both are empty.
double SilhouetteIoU(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b);
// The same over the pixels where `ignored` (the same size) is 0.
double SilhouetteIoUOutside(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b,
                            const std::vector<uint8_t>& ignored);

// SilhouetteIoUOutside counted only inside `model`'s bounding box grown by half its size
// on each side (every mask row-major, `width` pixels wide): a model silhouette against data
// that hold more than it (two hands: the other hand's data beyond it do not count). Throws
// std::invalid_argument when the masks are not of one image.
double SilhouetteIoUNear(const std::vector<uint8_t>& model, const std::vector<uint8_t>& data,
                         const std::vector<uint8_t>& ignored, int width);

// The silhouette of the model's hand (HandOnly: without its forearm Gaussians), for
// scoring against a hand mask, which ends at the wrist.
std::vector<uint8_t> HandSilhouette(const HandModel& model, const HandPose& theta,
                                    const CameraIntrinsics& camera);
// HandSilhouette against a hand mask: how the real frames and sequences are scored. (Of a
// sequence with object masks also outside the held object, SilhouetteIoUOutside: a hand
// mask is the visible hand, and the hand behind the object is neither in the mask nor
// wrong where the model has it.)
double HandMaskIoU(const HandModel& model, const HandPose& theta, const CameraIntrinsics& camera,
                   const std::vector<uint8_t>& hand_mask);

}  // namespace handtrack
