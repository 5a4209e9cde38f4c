#pragma once
/// The work of `montecarlo`, `table` and `map` on one process or across MPI ranks
/// (dist/transport.hpp, docs/mpi.md): each call does the one-process thing when the session is not
/// distributed; on rank 0 of several it hands the units out (runs, rows, the cells of one depth)
/// and returns the same result, in the same order; on a worker it computes units until rank 0
/// is done and returns nullopt (the worker writes nothing).
///
/// Under MPI, rank 0 alone reads and checks the inputs, makes the output folder and computes the
/// campaign's bounds (dist::StartGate); the workers wait for its word, then read the inputs
/// themselves (cheap) and never touch the output folder.
#include <CLI/CLI.hpp>
#include <optional>
#include <vector>

#include "skateproof/certify/paving.hpp"
#include "skateproof/certify/table.hpp"
#include "skateproof/dist/transport.hpp"
#include "skateproof/campaign/execute.hpp"

namespace skateproof::cli {

/// The worker threads of this process: `threads`, or oneTBB's default when 0.
long worker_threads(int threads);

/// --grace and --stall-timeout (dist::Timing), on the three distributed commands.
void add_timing_options(CLI::App* sub, dist::Timing& t);

/// A worker's start: rank 0's start-up bytes, or nullopt when rank 0 failed (it printed why).
/// An InputError the worker meets afterwards (an input rank 0 could read and this node cannot)
/// is worded with the rank by worker_input_error.
std::optional<std::string> worker_start(const dist::Session& s);
[[noreturn]] void worker_input_error(const dist::Session& s, const InputError& e);

/// campaign::execute, or its runs dispatched: rank 0 appends each record to OUT/runs.rec as it
/// arrives (RecordLog), so --resume continues a killed job; runs.rec then differs from the
/// one-process file in line order only. A failed append stops the job at once (InputError).
std::optional<campaign::ExecResult> run_campaign(const dist::Session& s,
                                                 const campaign::Campaign& c,
                                                 const campaign::Predicted& p,
                                                 const campaign::ExecOptions& o,
                                                 const dist::Timing& t = {});

/// certify::build_table, or its rows dispatched (then hooks.progress is called on rank 0 as rows
/// arrive; after hooks.cancel, or a worker's signal, the rows not back within the grace period
/// are "interrupted", as build_table marks those it skipped).
std::optional<std::vector<certify::TableRow>> run_table(const dist::Session& s,
                                                        const std::vector<model::Params>& sets,
                                                        const certify::CertifyOptions& co,
                                                        int threads,
                                                        const certify::TableHooks& hooks = {},
                                                        const dist::Timing& t = {});

/// certify::build_map, or the cells of each depth dispatched (one round per depth, so the
/// refinement and the result do not depend on the number of ranks; hooks as for run_table: after
/// a cancel the cells not back are undecided and the refinement stops, as build_map does).
std::optional<certify::MapResult> run_map(const dist::Session& s, const certify::Slice& slice,
                                          int threads, const certify::MapHooks& hooks = {},
                                          const dist::Timing& t = {});

}  // namespace skateproof::cli
