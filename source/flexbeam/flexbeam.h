#ifndef FLEXBEAM_FLEXBEAM_H
#define FLEXBEAM_FLEXBEAM_H
/** @file
Umbrella header: the whole public API of flexbeam, layer by layer (README,
"Layout"). */
// The beam model (plain C++/Eigen).
#include "flexbeam/model/BeamModel.h"
#include "flexbeam/model/SectionProfile.h"
// The Simbody layer.
#include "flexbeam/simbody/Beam.h"
#include "flexbeam/simbody/BeamLoad.h"
#include "flexbeam/simbody/BeamMeasure.h"
#include "flexbeam/simbody/BeamSubsystem.h"
#include "flexbeam/simbody/SimbodyEigen.h"
// The tools around runs.
#include "flexbeam/runs/HistoryRecorder.h"
#include "flexbeam/runs/Integrators.h"
#include "flexbeam/runs/Sweep.h"
#include "flexbeam/runs/Visualization.h"
// The analyses of a whole model.
#include "flexbeam/analysis/CampbellDiagram.h"
#include "flexbeam/analysis/Eigenproblem.h"
#include "flexbeam/analysis/Linearization.h"
#include "flexbeam/analysis/ModalAnalysis.h"
#endif
