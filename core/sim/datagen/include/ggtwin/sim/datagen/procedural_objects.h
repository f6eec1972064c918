// Random procedural objects of graspable size for dataset generation (boxes, cylinders,
// capsules, convex blobs, L-shaped pairs of boxes), so that most of the training data
// comes from shapes the evaluation sets do not contain. At least one horizontal extent
// of every object fits the KG-2's 70 mm opening when it lies on its largest face.
#pragma once

#include "ggtwin/sim/datagen/datagen_random.h"
#include "ggtwin/sim/object_spec.h"

namespace ggtwin::sim::datagen {

// Object `index` of a scene: name "procedural_<kind>_<index>", set "procedural", mass
// from its volume at a random density (clamped to 20-400 g), random friction 0.5-1.0.
ObjectSpec random_procedural_object(Rng& rng, int index);

}  // namespace ggtwin::sim::datagen
