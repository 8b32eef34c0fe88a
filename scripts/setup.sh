#!/usr/bin/env bash
# Sets up PeriGuru on a fresh Debian machine: Debian fonts and tools, then the Python packages
# (editable) into the python3 on PATH. Safe to run again. Plain, it installs what the main job and
# the tests need; the flags add the heavy parts, whose tests skip with a reason when they are absent.
set -euo pipefail
cd "$(dirname "$0")/.."

usage() {
  cat <<'EOF'
usage: bash scripts/setup.sh [--local-llm] [--train] [--mujoco] [--browser] [--dev] [--all]
  (plain)      the core, the test/sweep/report extras and every plugin without a flag below
  --local-llm  plugins/llamacpp: builds llama-cpp-python from source (about 6 min on 2 cores)
  --train      the [train] extra: torch==2.13.0 (CPU) and onnx, and Debian font packages, to retrain the shipped models
  --mujoco     plugins/mujoco: the MuJoCo rig simulator, with Debian's headless GL (EGL, OSMesa) and ffmpeg
  --browser    Debian's chromium, for the test that opens the episode report in a headless browser
  --dev        the [dev] extra: ruff, mypy and pre-commit (what .ci/run checks with)
  --all        all of the above (what .ci/run passes)
EOF
}

LOCAL_LLM=0 TRAIN=0 MUJOCO=0 BROWSER=0 DEV=0
for arg in "$@"; do
  case "$arg" in
    --local-llm) LOCAL_LLM=1 ;;
    --train) TRAIN=1 ;;
    --mujoco) MUJOCO=1 ;;
    --browser) BROWSER=1 ;;
    --dev) DEV=1 ;;
    --all) LOCAL_LLM=1 TRAIN=1 MUJOCO=1 BROWSER=1 DEV=1 ;;
    -h|--help) usage; exit 0 ;;
    *) echo "setup: unknown option $arg" >&2; usage >&2; exit 2 ;;
  esac
done

LOG="${PERIGURU_SETUP_LOG:-${TMPDIR:-/tmp}/periguru-setup.log}"
: >"$LOG"
START=$(date +%s)

# Runs one part with its output in $LOG, printing one line with the seconds it took (or the log's tail).
step() {
  local label="$1"; shift
  local began; began=$(date +%s)
  printf 'setup: %s ... ' "$label"
  if "$@" >>"$LOG" 2>&1; then
    echo "$(( $(date +%s) - began )) s"
  else
    echo "failed"
    grep -v "^WARNING: Location .* is ignored\|SetuptoolsDeprecationWarning\|^ *!!\|^ *\*\*\*\*" "$LOG" | tail -n 15 >&2
    echo "setup: the whole log is in $LOG" >&2
    exit 1
  fi
}

python3 -c 'import sys; sys.exit(sys.version_info < (3, 11))' || {
  echo "setup: PeriGuru needs Python 3.11 or newer; python3 is $(python3 -V 2>&1)" >&2; exit 1; }
if [ -z "${VIRTUAL_ENV:-}" ] && python3 -c 'import sys, sysconfig, pathlib
sys.exit(not (pathlib.Path(sysconfig.get_path("stdlib")) / "EXTERNALLY-MANAGED").exists())'; then
  echo "setup: this python3 is managed by Debian and refuses pip installs; make a virtual environment first:" >&2
  echo "  python3 -m venv .venv && . .venv/bin/activate && bash scripts/setup.sh" >&2
  exit 1
fi

# Debian packages: fonts and OCR for the simulated phone; headless GL and ffmpeg for MuJoCo; chromium.
APT_PACKAGES=(fonts-roboto fonts-material-design-icons-iconfont fonts-dejavu-core
              tesseract-ocr tesseract-ocr-eng libgl1 libglib2.0-0)
# Training draws its varied screens in many font families and scripts (fewer fonts still train).
[ "$TRAIN" = 1 ] && APT_PACKAGES+=(fonts-noto-core fonts-noto-cjk fonts-liberation2 fonts-lato fonts-open-sans
                                   fonts-cantarell fonts-freefont-ttf fonts-droid-fallback)
[ "$MUJOCO" = 1 ] && APT_PACKAGES+=(libegl1 libgl1-mesa-dri libosmesa6 ffmpeg)
[ "$BROWSER" = 1 ] && APT_PACKAGES+=(chromium)
missing=()
for package in "${APT_PACKAGES[@]}"; do
  dpkg -s "$package" >/dev/null 2>&1 || missing+=("$package")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  apt_install() {
    $SUDO apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq -o=Dpkg::Use-Pty=0 \
      --no-install-recommends "$@"
  }
  step "Debian packages (${missing[*]})" apt_install "${missing[@]}"
fi

# Python packages: one pip run (one resolve) for the core, its extras and the plugins.
export PIP_DISABLE_PIP_VERSION_CHECK=1 PIP_ROOT_USER_ACTION=ignore PIP_PROGRESS_BAR=off
PIP=(python3 -m pip install -q --no-warn-script-location)
extras="test,sweep,report"
[ "$TRAIN" = 1 ] && extras+=",train"
[ "$DEV" = 1 ] && extras+=",dev"
targets=(-e ".[$extras]") names=()
for plugin in plugins/*/; do
  plugin="${plugin%/}"
  [ -f "$plugin/pyproject.toml" ] || continue
  case "$(basename "$plugin")" in
    llamacpp) [ "$LOCAL_LLM" = 1 ] || continue ;;
    mujoco) [ "$MUJOCO" = 1 ] || continue ;;
  esac
  if [ -f "$plugin/setup-hook.sh" ]; then
    [ "$(basename "$plugin")" = llamacpp ] && ! python3 -c "import llama_cpp" >/dev/null 2>&1 &&
      echo "setup: llama-cpp-python builds from source next: about 6 minutes on 2 cores"
    step "$(basename "$plugin"): setup-hook.sh" bash "$plugin/setup-hook.sh"
  fi
  targets+=(-e "$plugin") names+=("$(basename "$plugin")")
done
step "Python packages (periguru[$extras]; plugins: ${names[*]:-none})" \
  "${PIP[@]}" "${targets[@]}"
# pyenv finds a new console script only after a rehash.
if command -v pyenv >/dev/null 2>&1; then pyenv rehash >/dev/null 2>&1 || true; fi

echo "setup: done in $(( $(date +%s) - START )) s. Try: periguru   (or: periguru plugins; python3 -m pytest -q)"
