#!/usr/bin/env bash
# Runs the Gappa proofs of vectors/proofs/*.g and checks what they prove.
#
# usage: gappa_proofs_test.sh <source dir>
#
# Each script carries machine-readable lines:
#   ## check: <goal expression> <= <limit>
#       the goal's interval in Gappa's "Results:" must lie within [-limit, limit]
#       (limit: a bc expression, e.g. 13 or 1/2^53);
#   ## assumes: <other script> <= <limit>
#       every checked bound of <other script> must be <= limit (the script uses
#       that bound as a hypothesis).
# A script fails if gappa exits non-zero, prints any warning (a failed dichotomy,
# a rewriting rule Gappa could not verify as an identity, ...), has no check
# line, a checked goal is missing from the results, or a bound exceeds its limit.
# Prints one line per script and a final "N passed, M failed"; exit 1 if M > 0.
set -euo pipefail

die() { echo "gappa_proofs_test: $*" >&2; exit 2; }

[[ $# -eq 1 ]] || die "usage: $0 <source dir>"
src=$1
dir=$src/vectors/proofs
[[ -d $dir ]] || die "no directory $dir"
command -v gappa >/dev/null || die "gappa not found in PATH"
command -v bc >/dev/null || die "bc not found in PATH"

shopt -s nullglob
scripts=("$dir"/*.g)
[[ ${#scripts[@]} -gt 0 ]] || die "no .g scripts in $dir"

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# Gappa's exact number ("-97b-3" = -97 * 2^-3, or an integer) -> bc expression of
# its absolute value.
to_bc() {
    local t=${1#-} t2
    t2=${t#+}
    if [[ $t2 =~ ^([0-9]+)b(-?[0-9]+)$ ]]; then
        local m=${BASH_REMATCH[1]} e=${BASH_REMATCH[2]}
        if (( e >= 0 )); then echo "($m * 2^$e)"; else echo "($m / 2^${e#-})"; fi
    elif [[ $t2 =~ ^[0-9]+$ ]]; then
        echo "$t2"
    else
        return 1
    fi
}

# le <gappa number> <limit bc expression>: exit 0 iff |number| <= limit
le() {
    local v
    v=$(to_bc "$1") || return 2
    local r
    r=$(printf 'scale=700\n%s <= (%s)\n' "$v" "$2" | BC_LINE_LENGTH=0 bc -q) || return 2
    [[ $r == 1 ]]
}

# The checked interval of <goal> in the results file: prints "lo hi".
interval_of() {
    local out=$1 goal=$2 line
    line=$(grep -F -- "  $goal in [" "$out" | head -n 1) || return 1
    # the decimal annotation of the upper bound, for the report (approximate)
    local dec
    dec=$(sed -n -e 's/.*, [^ ]* {\([^,]*\), 2^([^)]*)}\]$/\1/p' <<<"$line")
    # drop the "{decimal, 2^(...)}" annotations, keep the exact numbers
    line=$(sed -e 's/ {[^}]*}//g' <<<"$line")
    line=${line#*" in ["}
    line=${line%"]"*}
    echo "${line%%,*} ${line#*, } ${dec:-${line#*, }}"
}

# proved bounds per script (for the "assumes" lines): name -> max |bound| per check
declare -A proved_ok=()
declare -A proved_lines=()

declare -A report=()

run_one() {
    local g=$1 name out rc=0 msg=""
    name=$(basename "$g")
    out=$tmp/$name.out
    gappa "$g" >"$tmp/$name.proof" 2>"$out" || rc=$?
    if (( rc != 0 )); then
        msg="gappa exit status $rc: $(grep -v '^$' "$out" | head -n 3 | tr '\n' ' ')"
    elif grep -q '^Warning' "$out"; then
        msg="gappa warning: $(grep '^Warning' "$out" | head -n 1 | cut -c1-200)"
    fi
    local nchecks=0 summary=""
    if [[ -z $msg ]]; then
        local spec goal limit lo hi dec
        while IFS= read -r spec; do
            spec=${spec#"## check:"}
            spec=${spec# }
            goal=${spec% <= *}
            limit=${spec##* <= }
            nchecks=$((nchecks + 1))
            if ! read -r lo hi dec < <(interval_of "$out" "$goal"); then
                msg="goal '$goal' not in gappa's Results"
                break
            fi
            local s1=0 s2=0
            le "$lo" "$limit" || s1=$?
            le "$hi" "$limit" || s2=$?
            if (( s1 == 2 || s2 == 2 )); then
                msg="cannot parse the bound of '$goal': [$lo, $hi]"
                break
            fi
            if (( s1 != 0 || s2 != 0 )); then
                msg="'$goal' proved in [$lo, $hi], larger than the claimed $limit"
                break
            fi
            summary+=" [$goal] proved <= ~$dec, claimed <= $limit;"
            proved_lines[$name]+="$lo"$'\n'"$hi"$'\n'
        done < <(grep '^## check:' "$g")
        if [[ -z $msg && $nchecks -eq 0 ]]; then
            msg="no '## check:' line"
        fi
    fi
    if [[ -z $msg ]]; then
        proved_ok[$name]=1
        report[$name]="PASS $name:$summary"
        return 0
    fi
    report[$name]="FAIL $name: $msg"
    return 1
}

for g in "${scripts[@]}"; do
    run_one "$g" || true
done

# "assumes" lines: checked after every script ran.
for g in "${scripts[@]}"; do
    name=$(basename "$g")
    [[ ${proved_ok[$name]:-0} == 1 ]] || continue
    while IFS= read -r spec; do
        spec=${spec#"## assumes:"}
        spec=${spec# }
        other=${spec% <= *}
        limit=${spec##* <= }
        bad=""
        if [[ ${proved_ok[$other]:-0} != 1 ]]; then
            bad="assumes $other, which did not pass"
        else
            while IFS= read -r b; do
                [[ -n $b ]] || continue
                if ! le "$b" "$limit"; then bad="assumes $other <= $limit, but it proves $b"; fi
            done <<<"${proved_lines[$other]}"
        fi
        if [[ -n $bad ]]; then
            report[$name]="FAIL $name: $bad"
            proved_ok[$name]=0
            break
        fi
    done < <(grep '^## assumes:' "$g")
done

passed=0
failed=0
for g in "${scripts[@]}"; do
    name=$(basename "$g")
    echo "${report[$name]}"
    if [[ ${proved_ok[$name]:-0} == 1 ]]; then passed=$((passed + 1)); else failed=$((failed + 1)); fi
done
echo "$passed passed, $failed failed"
(( failed == 0 ))
