// The "opencv" plugin: OpenCV contrib's CSRT, KCF and MOSSE trackers behind the rgbdbench ABI.
// Colour only: the depth channel of the frame is ignored.
#include <rgbdbench/plugin.hpp>

#include "CsrtTracker.h"
#include "KcfTracker.h"
#include "MosseTracker.h"

using rgbdbench::trackers::CsrtTracker;
using rgbdbench::trackers::KcfTracker;
using rgbdbench::trackers::MosseTracker;

RGBDBENCH_PLUGIN_BEGIN("opencv", "1.0.0")
RGBDBENCH_TRACKER_TYPE_WITH_SCHEMA("csrt", "OpenCV CSR-DCF (cv::TrackerCSRT), colour only",
                                   rgbdbench::trackers::CsrtDefaultParametersJson(),
                                   rgbdbench::trackers::CsrtParameterSchemaJson(), CsrtTracker)
RGBDBENCH_TRACKER_TYPE_WITH_SCHEMA("kcf",
                                   "OpenCV KCF with colour names (cv::TrackerKCF), colour only",
                                   rgbdbench::trackers::KcfDefaultParametersJson(),
                                   rgbdbench::trackers::KcfParameterSchemaJson(), KcfTracker)
RGBDBENCH_TRACKER_TYPE_WITH_SCHEMA("mosse",
                                   "OpenCV MOSSE (cv::legacy::TrackerMOSSE), grey levels only",
                                   rgbdbench::trackers::MosseDefaultParametersJson(),
                                   rgbdbench::trackers::MosseParameterSchemaJson(), MosseTracker)
RGBDBENCH_PLUGIN_END()
