#pragma once
/// The work of `montecarlo`, `table` and `map` on one process or across MPI ranks
/// (dist/transport.hpp, docs/mpi.md): each call does the one-process thing when the session is not
/// distributed; on rank 0 of several it hands the units out (runs, rows, the cells of one depth)
/// and returns the same result, in the same order; on a worker it computes chunks until rank 0
/// is done and returns nullopt (the worker writes nothing).
#include <optional>
#include <vector>

#include "skateproof/certify/paving.hpp"
#include "skateproof/certify/table.hpp"
#include "skateproof/dist/transport.hpp"
#include "skateproof/campaign/execute.hpp"

namespace skateproof::cli {

/// The worker threads of this process: `threads`, or oneTBB's default when 0.
long worker_threads(int threads);

/// campaign::execute, or its runs dispatched: rank 0 appends each record to OUT/runs.rec as it
/// arrives (RecordLog), so --resume continues a killed job; runs.rec then differs from the
/// one-process file in line order only.
std::optional<campaign::ExecResult> run_campaign(const dist::Session& s,
                                                 const campaign::Campaign& c,
                                                 const campaign::Predicted& p,
                                                 const campaign::ExecOptions& o);

/// certify::build_table, or its rows dispatched (then hooks.progress is called on rank 0 as rows
/// arrive, and hooks.cancel is not read: mpirun's own signal handling stops the job).
std::optional<std::vector<certify::TableRow>> run_table(const dist::Session& s,
                                                        const std::vector<model::Params>& sets,
                                                        const certify::CertifyOptions& co,
                                                        int threads,
                                                        const certify::TableHooks& hooks = {});

/// certify::build_map, or the cells of each depth dispatched (one round per depth, so the
/// refinement and the result do not depend on the number of ranks; hooks as for run_table).
std::optional<certify::MapResult> run_map(const dist::Session& s, const certify::Slice& slice,
                                          int threads, const certify::MapHooks& hooks = {});

}  // namespace skateproof::cli
