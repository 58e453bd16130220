#!/usr/bin/env bash
# Installs what hart needs on Debian 12 with apt-get; safe to run again (does nothing when all is there).
# Mesa comes from bookworm-backports (Mesa 25): on sphere tracing its lavapipe is 2-17x faster than
# bookworm's Mesa 22.3 and, unlike 22.3, skips untaken branches, so early outs pay at all.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  libvulkan-dev vulkan-validationlayers vulkan-tools glslang-tools spirv-tools
  libglfw3-dev libglm-dev libopenimageio-dev openimageio-tools
  nlohmann-json3-dev libcli11-dev libgtest-dev
  libimgui-dev xvfb xauth libxtst6
  clang libclang-rt-14-dev
  python3 python3-matplotlib
)

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
apt_get() { "${sudo_cmd[@]}" env DEBIAN_FRONTEND=noninteractive apt-get "$@"; }

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done

# The archive address comes from the machine's own Debian source entry, in either apt format.
debian_archive() {
  local uri
  uri=$(grep -hs -A3 -E '^Types:.*deb' /etc/apt/sources.list.d/*.sources 2>/dev/null |
        awk '/^URIs:/ {for (i = 2; i <= NF; i++) print $i}' | grep -v -- '-security' | head -n1 || true)
  if [ -z "$uri" ]; then
    uri=$(grep -hs -E '^deb ' /etc/apt/sources.list /etc/apt/sources.list.d/*.list 2>/dev/null |
          grep -E ' bookworm( |$)' | grep -v -- '-security' | awk '{for (i = 2; i <= NF; i++) if ($i ~ /^[a-z]+:/) {print $i; exit}}' | head -n1 || true)
  fi
  printf '%s' "$uri"
}

backports_list=/etc/apt/sources.list.d/hart-bookworm-backports.list
need_update=0
if ! grep -rqs 'bookworm-backports' /etc/apt/sources.list /etc/apt/sources.list.d/; then
  archive=$(debian_archive)
  if [ -z "$archive" ]; then
    echo "install-deps: no Debian archive found in /etc/apt sources; cannot enable bookworm-backports" >&2
    exit 1
  fi
  echo "deb $archive bookworm-backports main" | "${sudo_cmd[@]}" tee "$backports_list" >/dev/null
  need_update=1
fi

mesa_version=$(dpkg-query -W -f='${Version}' mesa-vulkan-drivers 2>/dev/null || true)
mesa_major=${mesa_version%%.*}
mesa_major=${mesa_major#*:}
if [ ${#missing[@]} -eq 0 ] && [ -n "$mesa_major" ] && [ "$mesa_major" -ge 25 ] 2>/dev/null && [ $need_update -eq 0 ]; then
  echo "install-deps: everything is installed (Mesa $mesa_version)"
  exit 0
fi

apt_get update -q
if [ ${#missing[@]} -gt 0 ]; then
  apt_get install -y -q --no-install-recommends "${missing[@]}"
fi
# Upgrade every Mesa package together, so libgl/libegl/vulkan drivers stay at one version.
mesa_pkgs=(mesa-vulkan-drivers)
for p in libgl1-mesa-dri libglx-mesa0 libegl-mesa0 libglapi-mesa libgbm1 mesa-libgallium; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' && mesa_pkgs+=("$p")
done
apt_get install -y -q --no-install-recommends -t bookworm-backports "${mesa_pkgs[@]}"
echo "install-deps: Mesa $(dpkg-query -W -f='${Version}' mesa-vulkan-drivers)"
