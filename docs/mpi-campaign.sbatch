#!/bin/bash
# A Monte-Carlo campaign on a Slurm cluster (docs/mpi.md), resumable:
#   sbatch docs/mpi-campaign.sbatch CAMPAIGN.toml OUT_DIR
# One worker rank per node using all its cores (--threads), plus rank 0, the dispatcher and
# only writer, which needs little CPU and shares the first node (--overcommit). --resume starts
# afresh when OUT_DIR/runs.rec does not exist and otherwise runs only the missing runs, so the
# same script continues a job that hit its time limit, was cancelled or lost a node
# (`sbatch --dependency=afternotok:<jobid> ...` chains the next attempt).
#SBATCH --job-name=skateproof-mc
#SBATCH --nodes=100
#SBATCH --ntasks=101
#SBATCH --overcommit
#SBATCH --exclusive
#SBATCH --time=01:00:00
# SIGTERM 120 s before the limit: every rank stops starting runs, rank 0 writes the summary of
# what it has (missing_runs) and exits 3; the records are on disk either way.
#SBATCH --signal=TERM@120
set -euo pipefail
campaign=${1:?usage: sbatch docs/mpi-campaign.sbatch CAMPAIGN.toml OUT_DIR}
out=${2:?usage: sbatch docs/mpi-campaign.sbatch CAMPAIGN.toml OUT_DIR}
cores=${SLURM_CPUS_ON_NODE:-64}
# Debian's OpenMPI is built with PMIx: srun --mpi=pmix (or mpirun inside the allocation).
srun --mpi=pmix --distribution=block skateproof montecarlo "$campaign" --out "$out" \
  --threads "$cores" --resume
