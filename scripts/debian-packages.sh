# Sourced by the scripts that set a machine up:
#   install_missing WHO [--arch ARCH] PACKAGE...
# installs those of the Debian packages that are missing (as root; otherwise
# says which and exits 1). --arch adds a foreign architecture first, for
# PACKAGE:ARCH names. WHO prefixes the messages.
install_missing() {
  local who=$1 arch=
  shift
  if [[ ${1:-} == --arch ]]; then
    arch=$2
    shift 2
  fi
  local missing=()
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
  done
  ((${#missing[@]} == 0)) && return 0
  if [[ $(id -u) -ne 0 ]]; then
    echo "$who: missing Debian packages: ${missing[*]}; run as root or: apt-get install ${missing[*]}" >&2
    exit 1
  fi
  echo "$who: installing ${missing[*]}"
  [[ -n $arch ]] && dpkg --add-architecture "$arch"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
}
