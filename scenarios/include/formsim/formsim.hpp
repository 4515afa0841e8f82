#pragma once
// formsim's library in one header. A program that embeds formsim includes this and links
// formsim::scenarios (find_package(formsim); docs/library.md).
//
//   Session        a scenario being run, sample by sample, with live faults
//                  (scenarios/session.hpp): open a file or text with --set overrides,
//                  step() / runUntil(t) / run(), read lastRecord(), events(), digest(),
//                  summaryJson(), expectations(); inject() any [[faults]] entry now or
//                  later, endFault(), setRole(), holdReference(); fillSnapshot() to draw.
//   ScenarioRunner runs one to its end with outputs, as `formsim run` does (runner.hpp).
//   loadScenarioFile / loadScenarioText   TOML -> ScenarioDef with located diagnostics
//                  (loader.hpp), the immutable model a Session runs.
//   readRun        a finished run's summary.json, timeseries.csv, events.jsonl read back
//                  (run_files.hpp); timeseriesColumns() names every column (run_outputs.hpp).
//   faultKinds()   every fault kind described as data: keys, types, ranges (fault_kind.hpp);
//                  faultEntry() writes a FaultDef as a [[faults]] table (fault_writer.hpp).
//
// What is not here is internal: the drive train, the Box2D world, the communication layer
// and the equations are private to the engine; the renderer is formsim::render.

#include <formsim/engine/records.hpp>
#include <formsim/engine/scheme.hpp>
#include <formsim/engine/scheme_registry.hpp>
#include <formsim/engine/snapshot.hpp>
#include <formsim/faults/fault_kind.hpp>
#include <formsim/scenarios/diagnostics.hpp>
#include <formsim/scenarios/fault_writer.hpp>
#include <formsim/scenarios/loader.hpp>
#include <formsim/scenarios/run_files.hpp>
#include <formsim/scenarios/run_outputs.hpp>
#include <formsim/scenarios/runner.hpp>
#include <formsim/scenarios/session.hpp>
