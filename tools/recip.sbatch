#!/bin/sh
# recip.sbatch -- a sweep deck on SLURM: a job array with one array task per
# sweep task, and a collect job that runs when the array is over
# (--dependency=afterany), see doc/batch.md.
#
#   sh tools/recip.sbatch --submit DECK [OUT]    submit both (make slurm)
#   sbatch --array=0-5 tools/recip.sbatch DECK OUT [BIN]
#                                     task $SLURM_ARRAY_TASK_ID into OUT/task-NNNN/
#   sbatch --dependency=afterany:JOBID tools/recip.sbatch --collect DECK OUT [BIN]
#                                     OUT/sweep.dat from the tasks
#
# OUT defaults to output/<DECK without .deck>, as for bin/recip.  BIN is
# the binary: by default $RECIP, else the recip beside this script
# (../bin/recip from the source tree's tools/, ../../bin/recip from an
# installed PREFIX/share/recip/), else bin/recip in the current folder, else
# recip on PATH (--submit makes it absolute and passes it to the jobs).
# Installed, `recip-slurm DECK [OUT]` runs `--submit` from any folder.
# Extra sbatch options: SBATCH_ARGS (split at
# blanks, e.g. SBATCH_ARGS="--partition=short --time=1:00:00") or sbatch's
# own input variables (SBATCH_PARTITION, SBATCH_TIMELIMIT, ...).
# RECIP_ARRAY_MAX=N lets at most N array tasks run at once (--array=...%N).
# A task whose folder holds a checkpoint runs with --restart.  For a clean
# stop before the time limit: SBATCH_ARGS="--signal=B:TERM@600" (recip is
# exec'd, so it gets the signal, writes its checkpoint and exits 4).
# The jobs write their logs to OUT/slurm-JOB_TASK.out and
# OUT/slurm-JOB-collect.out.  A sweep of more tasks than the cluster's
# MaxArraySize (1001 by default) does not fit one array.
#
#SBATCH --job-name=recip
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1

set -u
usage() {
    echo "usage: sh tools/recip.sbatch --submit DECK [OUT]" >&2
    echo "       sbatch --array=0-N tools/recip.sbatch DECK OUT [BIN]" >&2
    echo "       sbatch --dependency=afterany:JOBID tools/recip.sbatch --collect DECK OUT [BIN]" >&2
    exit 2
}
mode=task
case ${1:-} in
    --submit) mode=submit; shift ;;
    --collect) mode=collect; shift ;;
    -*) usage ;;
esac
[ $# -ge 1 ] && [ $# -le 3 ] || usage
deck=$1
out=${2:-output/$(basename "$deck" .deck)}
here=$(dirname "$0")
if [ -n "${3:-}" ]; then
    RECIP=$3
elif [ -z "${RECIP:-}" ]; then
    RECIP=recip
    for b in "$here/../bin/recip" "$here/../../bin/recip" bin/recip; do
        [ -f "$b" ] && [ -x "$b" ] && { RECIP=$b; break; }
    done
fi

case $mode in
task)
    if [ -z "${SLURM_ARRAY_TASK_ID:-}" ]; then
        echo "recip.sbatch: SLURM_ARRAY_TASK_ID is not set: not a job array task" \
             "(submit with --submit, or sbatch --array=...)" >&2
        exit 2
    fi
    # a task stopped with a checkpoint (a time limit's signal, a periodic
    # one before a kill) goes on from it
    if [ -f "$(printf '%s/task-%04d' "$out" "$SLURM_ARRAY_TASK_ID")/checkpoint" ]; then
        exec "$RECIP" -q --restart --task "$SLURM_ARRAY_TASK_ID" -o "$out" "$deck"
    fi
    exec "$RECIP" -q --task "$SLURM_ARRAY_TASK_ID" -o "$out" "$deck"
    ;;
collect)
    exec "$RECIP" -q --collect -o "$out" "$deck"
    ;;
esac

# --submit: check the deck (a bad deck writes nothing), then submit
abs() { case $1 in /*) printf '%s\n' "$1" ;; *) printf '%s/%s\n' "$(pwd)" "$1" ;; esac; }
case $RECIP in
    */*) RECIP=$(abs "$RECIP") ;;
    *) RECIP=$(command -v "$RECIP") || { echo "recip.sbatch: no $RECIP in PATH" >&2; exit 2; } ;;
esac
command -v sbatch >/dev/null 2>&1 || { echo "recip.sbatch: sbatch not found (is SLURM installed?)" >&2; exit 2; }
n=$("$RECIP" --list "$deck") || exit 2
deck=$(abs "$deck")
out=$(abs "$out")
self=$(abs "$0")
# the jobs' logs go into OUT, which must exist when they start
made=""
[ -d "$out" ] || made=1
mkdir -p "$out" || exit 3
# shellcheck disable=SC2086
jid=$(sbatch --parsable \
        --array="0-$((n - 1))${RECIP_ARRAY_MAX:+%$RECIP_ARRAY_MAX}" \
        --output="$out/slurm-%A_%a.out" ${SBATCH_ARGS:-} \
        "$self" "$deck" "$out" "$RECIP") || {
    [ -n "$made" ] && rmdir "$out" 2>/dev/null
    exit 3
}
jid=${jid%%;*}
# shellcheck disable=SC2086
cid=$(sbatch --parsable --job-name=recip-collect \
        --dependency="afterany:$jid" --output="$out/slurm-%j-collect.out" \
        ${SBATCH_ARGS:-} "$self" --collect "$deck" "$out" "$RECIP") || {
    echo "recip.sbatch: the collect job was not submitted; cancelling array job $jid" >&2
    scancel "$jid"
    exit 3
}
cid=${cid%%;*}
echo "recip.sbatch: $n task(s) of $deck: array job $jid, collect job $cid" \
     "(afterany:$jid); results in $out/sweep.dat"
