// `lander mc submit`: a batch as a Slurm job array (one shard per task) and a merge job after it
#pragma once

#include <string>

#include "app/montecarlo/batch_options.h"
#include "app/montecarlo/slurm_script.h"

namespace lander::montecarlo {

struct SubmitOptions {
  BatchOptions batch;    // the batch, as for `lander mc`; out is the submission's directory and
                         // resume resubmits its unfinished shards
  SlurmOptions slurm;    // shards, time limit, partition, extra #SBATCH lines
  bool dry_run = false;  // print the scripts and the sbatch commands; write and submit nothing
  std::string lander;    // the lander binary the tasks run; "" = the one running now

  std::string Validate() const;  // "" or the offending option and why
};

// writes DIR/array.sh and DIR/merge.sh, submits the array held, the merge job after it, then
// releases the array, and records both job ids in DIR/submit.json. with batch.resume, DIR must
// hold the same batch: only its unfinished shards go again, after the previous array has ended,
// with a new merge job. returns 0 submitted (or printed: dry_run), 2 bad options (also a
// partition or an sbatch option the cluster rejects), 1 a scheduler failure (sbatch missing or
// failing). a failed submission leaves no job in the queue and DIR as it was before
int SubmitToSlurm(const SubmitOptions& options);

}  // namespace lander::montecarlo
