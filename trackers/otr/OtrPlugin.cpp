// The "otr" plugin table: one tracker type, "otr", whose "variant" parameter selects the
// paper's ablation (so far only "otr_3d_vs").
#include <rgbdbench/plugin.hpp>

#include "OtrParameters.h"
#include "OtrTracker.h"

RGBDBENCH_PLUGIN_BEGIN("otr", "0.1.0")
RGBDBENCH_TRACKER_TYPE("otr",
                       "OTR (Kart et al., CVPR 2019); so far OTR-3D-VS: CSR-DCF + colour/depth "
                       "segmentation + presence test",
                       rgbdbench::otr::OtrDefaultParametersJson(), rgbdbench::otr::OtrTracker)
RGBDBENCH_PLUGIN_END()
