// The default suite's sequences that test what a view-specific, 3D-model tracker (OTR) is for:
// views that come back. A full turn back to the first view (object on a turntable; camera
// orbiting a static object), a view seen long before re-appearing after a full occlusion, long
// sequences with repeated occlusions, and a turning object whose aspect and scale change by 3x
// or more before it returns upright. Suite.cpp puts them into the suite.
#pragma once

#include <cstdint>

#include "harness/synth/Suite.h"

namespace rgbdbench::synth {

// A toy robot on a turntable turns 360 deg, then stays on its first view for the last 30%.
SequenceScript ToyTurntable(uint32_t seed, int frames);
// The camera orbits 360 deg around a carton standing on the table (with a dolly), back to the
// first view for the last 12%.
SequenceScript CartonOrbit(uint32_t seed, int frames);
// A kettle shows its front, turns its back to the camera, is hidden by a person standing in
// front while it turns back, and re-appears with the front seen 100 frames before; two more
// full occlusions by passing folders and one partial by an arm.
SequenceScript KettleRevisit(uint32_t seed, int frames);
// A mug pushed back and forth along the table behind a standing carton (a full occlusion at
// every pass) and a bottle (partial), turning its handle round; a person walks past once.
SequenceScript MugOcclusions(uint32_t seed, int frames);
// A bottle is picked up from the far end of the table, tipped over to lying (aspect 1:3.5 to
// 3.5:1) while brought 2.3x closer, spun about its axis and set upright again.
SequenceScript BottleTipping(uint32_t seed, int frames);

}  // namespace rgbdbench::synth
