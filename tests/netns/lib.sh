# Helpers of the namespace tests (sourced).

fail() { echo "FAIL: $*" >&2; exit 1; }

# Exit 77 (CTest SKIP) unless this process may create network namespaces.
require_netns() {
  [ "$(id -u)" = 0 ] || { echo "SKIP: network namespaces need root (uid $(id -u))"; exit 77; }
  command -v ip >/dev/null || { echo "SKIP: ip (Debian iproute2) not installed"; exit 77; }
  local probe="rcprobe-$$"
  ip netns add "$probe" 2>/dev/null || { echo "SKIP: 'ip netns add' not permitted here"; exit 77; }
  ip netns del "$probe"
}

# short_slope SRC DST [DURATION_S]: the slope-climb scenario cut to 1.5 s (about 1500 steps,
# as the distributed tests do) or to DURATION_S.
short_slope() {
  node -e '
    const fs = require("fs");
    const [src, dst, duration] = process.argv.slice(1);
    const j = JSON.parse(fs.readFileSync(src, "utf8"));
    j.duration_s = Number(duration);
    j.settle_s = 0.3;
    j.steady_state = {start_s: 0.5, end_s: j.duration_s};
    fs.writeFileSync(dst, JSON.stringify(j, null, 1));
  ' "$1" "$2" "${3:-1.5}"
}

json_get() { node -e 'const j = JSON.parse(require("fs").readFileSync(process.argv[1], "utf8")); const v = j[process.argv[2]]; console.log(typeof v === "object" ? JSON.stringify(v) : v);' "$1" "$2"; }

# same_series A B: timeseries.csv files identical byte for byte.
same_series() {
  [ -s "$1" ] || fail "$1 missing or empty"
  [ -s "$2" ] || fail "$2 missing or empty"
  cmp -s "$1" "$2" || {
    diff <(head -c 2000 "$1") <(head -c 2000 "$2") | head -5 >&2 || true
    fail "$1 and $2 differ ($(wc -l <"$1") vs $(wc -l <"$2") lines)"
  }
}

# nothing_left PREFIX DOMAIN: no namespace named PREFIX-* and no node process on DOMAIN.
nothing_left() {
  local left
  left="$(ip netns list | awk '{ print $1 }' | grep -F -- "$1-" || true)"
  [ -z "$left" ] || fail "namespaces left behind: $left"
  left="$(pgrep -af -- "node --role [a-z]+ --domain $2 " || true)"
  [ -z "$left" ] || fail "processes left on domain $2: $left"
}
