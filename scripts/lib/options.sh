# The option loop of the project's long-check scripts (scripts/stress.sh, soak.sh,
# fault_cases.sh), sourced by them:
#
#   parse_options SPEC... -- "$@"
#     SPEC --name=var    the option takes a value, stored in $var (an empty value is refused)
#          --name=var!   a switch: $var becomes 1
#
# -h/--help prints the script's header (its comment lines after the first, up to the first line
# that is not a comment) and exits 0. An unknown option, or one without its value, is named on
# stderr and exits 2.

# The header comment of the running script, without the comment marks.
print_usage() { awk 'NR > 1 { if (!/^#/) exit; sub(/^# ?/, ""); print }' "$0"; }

parse_options() {
  local -a specs=()
  while [ $# -gt 0 ] && [ "$1" != "--" ]; do specs+=("$1"); shift; done
  [ $# -gt 0 ] && shift
  local me spec name var found
  me="$(basename "$0" .sh)"
  while [ $# -gt 0 ]; do
    if [ "$1" = -h ] || [ "$1" = --help ]; then print_usage; exit 0; fi
    found=0
    for spec in "${specs[@]}"; do
      name="${spec%%=*}" var="${spec#*=}"
      [ "$1" = "$name" ] || continue
      found=1
      if [ "${var%!}" != "$var" ]; then
        printf -v "${var%!}" '%s' 1
        shift
      else
        [ $# -ge 2 ] && [ -n "$2" ] || { echo "$me: $1 needs a value (--help)" >&2; exit 2; }
        printf -v "$var" '%s' "$2"
        shift 2
      fi
      break
    done
    [ "$found" = 1 ] || { echo "$me: unknown option $1 (--help lists them)" >&2; exit 2; }
  done
}
