# Benchmark programs: each prints its figures; none is a timed test.
function(skateproof_bench name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_compile_definitions(${name} PRIVATE SKATEPROOF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()
skateproof_bench(bench_interval skateproof::scalar)
skateproof_bench(bench_certify skateproof::certify)
skateproof_bench(bench_map skateproof::certify cli_map TBB::tbb)
# bench_table [GRID.toml] [--threads N] [--max-boxes B]: `skateproof table`'s rows per second.
skateproof_bench(bench_table skateproof::certify skateproof::model TBB::tbb)
skateproof_bench(bench_verify skateproof::checker)
skateproof_bench(bench_sim skateproof::sim)
skateproof_bench(bench_campaign skateproof::campaign)
# [mpirun -np N] bench_mpi CAMPAIGN.toml: docs/mpi.md's figures.
skateproof_bench(bench_mpi skateproof::campaign skateproof::dist)
skateproof_bench(bench_bounds skateproof::appendix)
# bench_validated [T_END [ORDER [taylor|first]]]: docs/validated.md's figures.
skateproof_bench(bench_validated skateproof::validated skateproof::campaign skateproof::io)
# bench_bursts CAMPAIGN.toml [N [--series]]: the inputs a campaign's runs ask for (docs/validated.md).
skateproof_bench(bench_bursts skateproof::campaign skateproof::validated)
