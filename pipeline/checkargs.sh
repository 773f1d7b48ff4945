#!/bin/sh
# make's RESULTS and CORES, checked when make reads the Makefile, before any recipe runs (so before
# the build, the lock's mkdir and Snakemake): prints what is wrong, naming the variable and what
# is allowed, or nothing. Plain sh and coreutils (realpath): it runs before `make deps`.
#   pipeline/checkargs.sh results|cores VALUE
what=$1 v=$2
root=$(cd "$(dirname "$0")/.." && pwd -P)
case $what in
cores)
    case $v in
    '' | *[!0-9]* | 0*) echo "CORES=$v: CORES is the number of jobs Snakemake runs at once, a whole number >= 1 (e.g. CORES=2)" ;;
    esac ;;
results)
    allowed="RESULTS is the folder of the pipeline's results, made if missing: a folder of its own, not the filesystem root, the checkout or a folder that holds it, nor an existing file that is not a folder"
    if [ -z "$v" ]; then echo "RESULTS is empty: $allowed"; exit 0; fi
    r=$(realpath -m -- "$v" 2>/dev/null) || { echo "RESULTS=$v: cannot be resolved: $allowed"; exit 0; }
    if [ "$r" = / ]; then echo "RESULTS=$v is the filesystem root: $allowed"
    elif [ -e "$v" ] && [ ! -d "$v" ]; then echo "RESULTS=$v exists and is not a folder: $allowed"
    elif [ "$r" = "$root" ]; then echo "RESULTS=$v is the checkout ($root): $allowed"
    else
        case $root/ in
        "$r"/*) echo "RESULTS=$v ($r) holds the checkout ($root): $allowed" ;;
        esac
    fi ;;
*) echo "checkargs.sh: unknown check '$what'" ;;
esac
