#pragma once
/// @file
/// Umbrella header of horopter::foveation (Ude & Asfour 2008, Secs. 2–3):
/// the wide/narrow camera geometry (Eqs. 1–8), the narrow depth from the
/// wide stereo pair, the tracker's ellipse and the object window of
/// constant size.
#include "horopter/foveation/wide_narrow.hpp"
#include "horopter/foveation/stereo_depth.hpp"
#include "horopter/foveation/ellipse.hpp"
#include "horopter/foveation/window.hpp"
#include "horopter/foveation/tracker.hpp"
#include "horopter/foveation/gaze.hpp"
