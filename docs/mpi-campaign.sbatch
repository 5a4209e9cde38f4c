#!/bin/bash
# A Monte-Carlo campaign on a Slurm cluster (docs/mpi.md, "Slurm"), requeued until it is done:
#   sbatch docs/mpi-campaign.sbatch CAMPAIGN.toml OUT_DIR
# One worker rank per node using all its cores (--threads), plus rank 0, the dispatcher and
# only writer, which needs little CPU and shares the first node (--overcommit).
#SBATCH --job-name=skateproof-mc
#SBATCH --nodes=100
#SBATCH --ntasks=101
#SBATCH --overcommit
#SBATCH --exclusive
# Each task may use the node's cores: without this, a site that binds tasks to CPUs gives a
# worker one CPU for its 64 threads. Set it to the node's core count.
#SBATCH --cpus-per-task=64
#SBATCH --time=01:00:00
# SIGTERM to the batch shell 300 s before the limit (B:): the trap below passes it to the job
# step (every rank stops dispatching, rank 0 writes the summary of what it has, with
# missing_runs, and exits 3), then requeues this same job, which resumes from runs.rec.
#SBATCH --signal=B:TERM@300
#SBATCH --requeue
#SBATCH --open-mode=append
set -uo pipefail
campaign=${1:?usage: sbatch docs/mpi-campaign.sbatch CAMPAIGN.toml OUT_DIR}
# OUT_DIR must be on a file system every node sees (rank 0 alone writes it, but a requeued job
# may get another first node); skateproof must be on PATH on every node (the build's
# build/src/skateproof/cli, or /usr/local/bin after `cmake --install build`).
out=${2:?usage: sbatch docs/mpi-campaign.sbatch CAMPAIGN.toml OUT_DIR}
command -v skateproof >/dev/null || { echo "skateproof is not on PATH" >&2; exit 2; }
threads=${SLURM_CPUS_PER_TASK:-64}

requeued=0
on_term() {
  requeued=1
  kill -TERM "$step" 2>/dev/null  # srun passes SIGTERM to every task
  scontrol requeue "$SLURM_JOB_ID"
}
trap on_term TERM

# --resume starts afresh when OUT_DIR/runs.rec does not exist and otherwise runs only the runs
# it lacks, so each requeued attempt continues where the last one stopped (also after a lost
# node: Open MPI then ends the whole job, and the records that reached rank 0 are kept).
# Debian's OpenMPI is built with PMIx: srun --mpi=pmix (or mpirun inside the allocation).
srun --mpi=pmix --distribution=block --cpus-per-task="$threads" skateproof montecarlo \
  "$campaign" --out "$out" --threads "$threads" --resume --grace 20 &
step=$!
wait "$step"
rc=$?
if [ "$requeued" -eq 1 ]; then  # the first wait returned when the trap ran
  wait "$step"
  rc=$?
fi
exit "$rc"
