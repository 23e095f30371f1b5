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
RGBDBENCH_TRACKER_TYPE("csrt", "OpenCV CSR-DCF (cv::TrackerCSRT), colour only",
                       rgbdbench::trackers::CsrtDefaultParametersJson(), CsrtTracker)
RGBDBENCH_TRACKER_TYPE("kcf", "OpenCV KCF with colour names (cv::TrackerKCF), colour only",
                       rgbdbench::trackers::KcfDefaultParametersJson(), KcfTracker)
RGBDBENCH_TRACKER_TYPE("mosse", "OpenCV MOSSE (cv::legacy::TrackerMOSSE), grey levels only",
                       rgbdbench::trackers::MosseDefaultParametersJson(), MosseTracker)
RGBDBENCH_PLUGIN_END()
