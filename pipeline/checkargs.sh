#!/bin/sh
# make's RESULTS, CORES and QUICK, checked when make reads the Makefile, before any recipe runs (so
# before the build, the lock's mkdir and Snakemake): prints what is wrong, naming the variable and
# what is allowed, or nothing. Plain sh and coreutils (realpath): it runs before `make deps`.
# pipeline/taga/pconfig.py (results_problem) says the same to Snakemake run by hand.
#   pipeline/checkargs.sh results|cores|quick VALUE
#   pipeline/checkargs.sh paths|numbers|words NAME=VALUE...
what=$1 v=$2
root=$(cd "$(dirname "$0")/.." && pwd -P)
case $what in
cores)
    case $v in
    '' | *[!0-9]* | 0*) echo "CORES=$v: CORES is the number of jobs Snakemake runs at once, a whole number >= 1 (e.g. CORES=2)" ;;
    esac ;;
quick)
    case $v in
    0 | 1) ;;
    *) echo "QUICK=$v: QUICK is 0 (the full pipeline) or 1 (coarse sweeps and short runs)" ;;
    esac ;;
results)
    allowed="RESULTS is the folder of the pipeline's results, made if missing: a writable folder of its own, named with A-Z a-z 0-9 . _ / + - only, not the filesystem root, the checkout or a folder that holds it, one of its source or control folders (.git, params, build, .venv, c, include, pipeline, report, tests, bench; results/ is allowed), a top-level or system folder (/tmp, /etc, /usr, /var, /proc, ...; /tmp/NAME and /var/tmp/NAME are allowed), nor an existing file that is not a folder"
    if [ -z "$v" ]; then echo "RESULTS is empty: $allowed"; exit 0; fi
    case $v in
    *[!A-Za-z0-9._/+-]*) echo "RESULTS=$v has a character outside A-Z a-z 0-9 . _ / + -: $allowed"; exit 0 ;;
    -*) echo "RESULTS=$v starts with '-': $allowed"; exit 0 ;;
    esac
    r=$(realpath -m -- "$v" 2>/dev/null) || { echo "RESULTS=$v: cannot be resolved: $allowed"; exit 0; }
    # the folder of the checkout's git data: .git, or where a worktree's .git file points
    gitdirs="$root/.git"
    if [ -f "$root/.git" ]; then
        g=$(sed -n 's/^gitdir: //p' "$root/.git")
        [ -n "$g" ] && g=$(realpath -m -- "$g") && gitdirs="$gitdirs $g $(realpath -m -- "$g/../..")"
    fi
    under() {  # under PATH FOLDER...: PATH is one of the folders or inside one
        p=$1; shift
        for d in "$@"; do case $p/ in "$d"/*) return 0 ;; esac; done
        return 1
    }
    top=${r#/}
    if [ "$r" = / ]; then echo "RESULTS=$v is the filesystem root: $allowed"
    elif [ -e "$v" ] && [ ! -d "$v" ]; then echo "RESULTS=$v exists and is not a folder: $allowed"
    elif [ "$r" = "$root" ]; then echo "RESULTS=$v is the checkout ($root): $allowed"
    # a top-level or system folder is named as such first, wherever the checkout lies (a clone in /tmp)
    elif [ "${top#*/}" = "$top" ]; then echo "RESULTS=$v ($r) is a top-level folder: $allowed"
    elif [ "$r" = /var/tmp ] || { under "$r" /var && ! under "$r" /var/tmp; } \
        || under "$r" /etc /proc /sys /dev /usr /bin /sbin /boot /lib /lib32 /lib64 /libx32 /run; then
        echo "RESULTS=$v ($r) is in a system folder: $allowed"
    elif under "$root" "$r"; then echo "RESULTS=$v ($r) holds the checkout ($root): $allowed"
    elif under "$r" $gitdirs; then echo "RESULTS=$v ($r) is in the checkout's git data: $allowed"
    elif under "$r" "$root/params" "$root/build" "$root/.venv" "$root/c" "$root/include" "$root/pipeline" \
        "$root/report" "$root/tests" "$root/bench"; then
        echo "RESULTS=$v ($r) is in a source or control folder of the checkout: $allowed"
    else
        # writable: the folder itself, or the nearest folder above it that exists
        e=$r
        while [ ! -e "$e" ]; do e=$(dirname -- "$e"); done
        if [ ! -d "$e" ]; then echo "RESULTS=$v ($r): $e is not a folder: $allowed"
        elif [ ! -w "$e" ] || [ ! -x "$e" ]; then echo "RESULTS=$v ($r): $e is not writable: $allowed"
        fi
    fi ;;
paths | numbers | words)
    # NAME=VALUE...: make variables that reach a shell, each of the characters its kind allows
    shift
    case $what in
    paths) chars='A-Za-z0-9._/+-' bad='*[!A-Za-z0-9._/+-]*' ;;
    numbers) chars='0-9 . e E + -' bad='*[!0-9.eE+-]*' ;;
    words) chars='A-Za-z0-9 . _ / + - = : , and spaces' bad='*[!A-Za-z0-9._/+=:,\ -]*' ;;
    esac
    for a in "$@"; do
        n=${a%%=*} x=${a#*=}
        # shellcheck disable=SC2254
        case $x in
        $bad) echo "$n=$x has a character outside $chars (make gives it to the shell)"; exit 0 ;;
        esac
        if [ "$what" = paths ]; then case $x in -*) echo "$n=$x starts with '-' (a path, not an option)"; exit 0 ;; esac; fi
    done ;;
*) echo "checkargs.sh: unknown check '$what'" ;;
esac
