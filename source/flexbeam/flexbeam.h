#ifndef FLEXBEAM_FLEXBEAM_H
#define FLEXBEAM_FLEXBEAM_H
/** @file
Umbrella header: the whole public API of flexbeam. */
#include "flexbeam/simbody/Beam.h"
#include "flexbeam/simbody/BeamMeasure.h"
#include "flexbeam/model/BeamModel.h"
#include "flexbeam/simbody/BeamSubsystem.h"
#include "flexbeam/runs/HistoryRecorder.h"
#include "flexbeam/runs/Integrators.h"
#include "flexbeam/model/SectionProfile.h"
#include "flexbeam/runs/Sweep.h"
#include "flexbeam/runs/Visualization.h"
#endif
