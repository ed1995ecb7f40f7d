#ifndef FLEXBEAM_FLEXBEAM_H
#define FLEXBEAM_FLEXBEAM_H
/** @file
Umbrella header: the whole public API of flexbeam. */
#include "flexbeam/Beam.h"
#include "flexbeam/BeamMeasure.h"
#include "flexbeam/BeamModel.h"
#include "flexbeam/BeamSubsystem.h"
#include "flexbeam/HistoryRecorder.h"
#include "flexbeam/Integrators.h"
#include "flexbeam/SectionProfile.h"
#include "flexbeam/Sweep.h"
#include "flexbeam/Visualization.h"
#endif
