#!/bin/bash
#SBATCH --array=1-8 --cpus-per-task=2 --requeue
# sbatch scripts/sweep_array.sbatch DATA [more sweep options], from the folder holding build/
build/eval/handtrack sweep --data "$1" --out sweep-$SLURM_ARRAY_TASK_ID \
    --param weights.col=0.25,0.5,1,2 --param alpha=0,0.25,0.5,0.75 \
    --shard $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT --threads $SLURM_CPUS_PER_TASK "${@:2}"
# afterwards: build/eval/handtrack merge sweep-* --out sweep
