# bash completion for formbench: subcommands, their flags, and files or folders for arguments.
# Installed as share/bash-completion/completions/formbench (bash-completion loads it on first use);
# from a checkout: source apps/formbench/formbench-completion.bash
# Written by hand from the CLI in this folder; tests/install/completion_test.py fails when a
# subcommand or flag of `formbench ... --help` is missing here, or one here no longer exists.
# Needs nothing from the bash-completion package.

# Subcommands of a command path ("" is the top level).
_formbench_subcommands() {
  case $1 in
    "") echo "env trial run merge tables compare claims report bench" ;;
    env) echo "validate show generate" ;;
  esac
}

# Flags of a command path.
_formbench_flags() {
  case $1 in
    "") echo "--help -h --version" ;;
    env | "env validate" | "env show") echo "--help -h" ;;
    tables) echo "--help -h --zero-rule --wait" ;;
    merge) echo "--help -h --out --wait" ;;
    "env generate") echo "--help -h --seed --agents --threats --obstacles --waypoints --clearance --obstacle-clearance --threat-max-distance --obstacle-max-distance --grid-spacing --name --description --out" ;;
    trial) echo "--help -h --env --method --true-cost --seed --steps --trace --set --experiment --brief --from --run" ;;
    run) echo "--help -h --jobs -j --set --out --shard --force --quiet -q --dry-run --wait --cache" ;;
    compare) echo "--help -h --tolerance --junit" ;;
    claims) echo "--help -h --junit" ;;
    report) echo "--help -h --out --baseline --tolerance --claims" ;;
    bench) echo "--help -h --quick --json --repeats --root --only" ;;
  esac
}

# What the positional arguments of a command path are: yaml, folder, path (file or folder) or none.
_formbench_positional() {
  case $1 in
    "env validate" | "env show" | run) echo yaml ;;
    merge | tables | report) echo folder ;;
    compare) echo path ;;  # an output folder or its tables.csv
    claims) echo path ;;   # a result folder, then a claims YAML
    *) echo none ;;
  esac
}

# Completes the value of `flag` of a command path; returns 1 when the flag takes no value.
_formbench_flag_value() {
  local path=$1 flag=$2 cur=$3
  case "$path:$flag" in
    "trial:--env" | "trial:--method" | "report:--claims") _formbench_complete yaml "$cur" ;;
    "env generate:--out" | "trial:--trace" | "trial:--experiment" | "bench:--json" | \
      "compare:--junit" | "claims:--junit" | "report:--out") _formbench_complete file "$cur" ;;
    "report:--baseline") _formbench_complete path "$cur" ;;
    "run:--out" | "merge:--out" | "bench:--root" | "trial:--from") _formbench_complete folder "$cur" ;;
    "trial:--true-cost") mapfile -t COMPREPLY < <(compgen -W "protection obstacle violation" -- "$cur") ;;
    "bench:--only") mapfile -t COMPREPLY < <(compgen -W "methods allocations certificate planner scaling experiment" -- "$cur") ;;
    "tables:--zero-rule") mapfile -t COMPREPLY < <(compgen -W "resolution_floor lowest_positive" -- "$cur") ;;
    # Free values (numbers, names, key.path=value): nothing to offer.
    "env generate:--"* | trial:--seed | trial:--steps | trial:--set | trial:--run | run:--jobs | run:-j | run:--set | \
      run:--shard | compare:--tolerance | report:--tolerance | bench:--repeats) COMPREPLY=() ;;
    *) return 1 ;;
  esac
}

_formbench_complete() {
  local kind=$1 cur=$2
  compopt -o filenames 2>/dev/null
  case $kind in
    yaml) mapfile -t COMPREPLY < <(compgen -d -- "$cur"; compgen -f -X '!*.yaml' -- "$cur"; compgen -f -X '!*.yml' -- "$cur") ;;
    folder) mapfile -t COMPREPLY < <(compgen -d -- "$cur") ;;
    file | path) mapfile -t COMPREPLY < <(compgen -f -- "$cur") ;;
  esac
}

_formbench() {
  local cur=${COMP_WORDS[COMP_CWORD]} prev=${COMP_WORDS[COMP_CWORD - 1]}
  # `--out=DIR`: bash splits at '=' (COMP_WORDBREAKS), so the flag is one or two words back.
  [[ $cur == = ]] && cur=""
  [[ $prev == = && $COMP_CWORD -ge 2 ]] && prev=${COMP_WORDS[COMP_CWORD - 2]}
  COMPREPLY=()

  # The command path: the subcommands among the words before the cursor, in order.
  local path="" i word
  for ((i = 1; i < COMP_CWORD; i++)); do
    word=${COMP_WORDS[i]}
    if [[ " $(_formbench_subcommands "$path") " == *" $word "* ]]; then
      path=${path:+$path }$word
    fi
  done

  if [[ $prev == -* ]] && _formbench_flag_value "$path" "$prev" "$cur"; then
    return 0
  fi
  local subcommands positional
  subcommands=$(_formbench_subcommands "$path")
  positional=$(_formbench_positional "$path")
  if [[ $cur == -* || ( -z $subcommands && $positional == none ) ]]; then
    mapfile -t COMPREPLY < <(compgen -W "$(_formbench_flags "$path")" -- "$cur")
  elif [[ -n $subcommands ]]; then
    mapfile -t COMPREPLY < <(compgen -W "$subcommands" -- "$cur")
  else
    _formbench_complete "$positional" "$cur"
  fi
  return 0
}
complete -F _formbench formbench
