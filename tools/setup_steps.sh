# Set-up you can watch (sourced by tools/install-deps.sh and tools/build.sh): each step says what it
# is doing on stderr, how long it took, and a failure names the step. A machine where everything is
# already there hears nothing but the steps that still had work.
setup_started=${setup_started:-$SECONDS}
setup_worked=${setup_worked:-0}

# step NAME COMMAND...: runs COMMAND as the step NAME.
step() {
  local name=$1 started=$SECONDS
  shift
  echo "[setup] $name ..." >&2
  if ! "$@"; then
    echo "[setup] FAILED: $name (after $((SECONDS - started)) s); the messages above say why" >&2
    exit 1
  fi
  echo "[setup] $name: done in $((SECONDS - started)) s" >&2
  setup_worked=1
}

# apt_install PACKAGE...: apt-get install, with a line at every tenth of the download and of the install.
apt_install() {
  "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends -o APT::Status-Fd=3 "$@" 3>&1 1>/dev/null |
    awk -F: '/^(dlstatus|pmstatus)/ {
      what = ($1 == "dlstatus") ? "fetching" : "installing"; tenth = int($3 / 10) * 10
      if (what != last || tenth != shown) { printf "[setup]   %s %3d%%  %s\n", what, tenth, $4 > "/dev/stderr"; fflush("/dev/stderr") }
      last = what; shown = tenth }'
}

# setup_done: the whole set-up's time, if any step had work.
setup_done() {
  [ "$setup_worked" = 1 ] && echo "[setup] ready in $((SECONDS - setup_started)) s" >&2
  return 0
}
