// The "otr" plugin table: one tracker type, "otr", whose bool parameters "preimage" and
// "view_specific" select the paper's variants (both true, the default: OTR).
#include <rgbdbench/plugin.hpp>

#include "OtrParameters.h"
#include "OtrTracker.h"

RGBDBENCH_PLUGIN_BEGIN("otr", "0.1.0")
RGBDBENCH_TRACKER_TYPE_WITH_SCHEMA("otr",
                                   "OTR (Kart et al., CVPR 2019): CSR-DCF + colour/depth "
                                   "segmentation + presence test + 3D pre-image + view-specific "
                                   "snapshots; preimage/view_specific false give OTR-VS and "
                                   "OTR-3D-VS",
                                   rgbdbench::otr::OtrDefaultParametersJson(),
                                   rgbdbench::otr::OtrParameterSchemaJson(),
                                   rgbdbench::otr::OtrTracker)
RGBDBENCH_PLUGIN_END()
