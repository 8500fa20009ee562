#!/bin/bash
# tools/build-lammps takes the deb-src mirror from apt's own configuration:
# its debian_archive_uri on fake /etc/apt trees (APT_ETC) gives the URI of
# the entry whose suites hold this system's codename, in deb822 (.sources)
# and one-line (.list, with [options]) form, never a -security entry, and
# nothing when there is none (build-lammps then stops with an ERROR).
# usage: check_build_lammps_mirror.sh TOOLS_DIR
set -euo pipefail
source <(sed -n '/^debian_archive_uri()/,/^}/p' "$1/build-lammps")
codename=$(. /etc/os-release && echo "$VERSION_CODENAME")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/a/sources.list.d" "$tmp/b/sources.list.d" "$tmp/c/sources.list.d"
cat > "$tmp/a/sources.list.d/debian.sources" <<EOT
Types: deb
URIs: http://security.example.org/debian-security
Suites: $codename-security
Components: main

Types: deb
# a comment line
URIs: http://mirror.example.org/debian
Suites: $codename $codename-updates
Components: main
EOT
echo "deb [signed-by=/k.gpg arch=amd64] http://other.example.org/deb $codename main" \
  > "$tmp/b/sources.list"
echo "deb http://security.example.org/s $codename-security main" >> "$tmp/b/sources.list"
got_a=$(APT_ETC=$tmp/a debian_archive_uri | head -n 1)
got_b=$(APT_ETC=$tmp/b debian_archive_uri | head -n 1)
got_c=$(APT_ETC=$tmp/c debian_archive_uri | head -n 1)
echo "deb822: '$got_a'; one-line: '$got_b'; none: '$got_c'"
[ "$got_a" = http://mirror.example.org/debian ]
[ "$got_b" = http://other.example.org/deb ]
[ -z "$got_c" ]
echo PASS
