#!/usr/bin/env bash
# Regenerates every committed certificate proofs/certificates/<set>.cert whole: hypothesis 1's
# cases and the Appendix constant records, with the one command that writes both
# (docs/certificate.md):
#   skateproof bounds data/params/<set>.toml --reference data/bounds/<set>.toml --certificate FILE
# (`certify --certificate` writes hypothesis 1 only: a valid certificate without the constants,
# not the committed one.) CTest `certificate_regenerate` runs this script into the build tree and
# compares every file it writes with the committed one, byte for byte.
#
# usage: scripts/regenerate-certificates.sh [--exe SKATEPROOF] [--out DIR]
#   --exe  the program (default: skateproof on PATH, else build/src/skateproof/cli/skateproof)
#   --out  where to write <set>.cert (default: proofs/certificates, i.e. in place)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
exe=""
out="$root/proofs/certificates"
while [ $# -gt 0 ]; do
  case "$1" in
    --exe) exe="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    *) echo "regenerate-certificates.sh: unknown argument '$1' (--exe SKATEPROOF, --out DIR)" >&2
       exit 2 ;;
  esac
done
if [ -z "$exe" ]; then
  exe="$(command -v skateproof || true)"
  [ -n "$exe" ] || exe="$root/build/src/skateproof/cli/skateproof"
fi
mkdir -p -- "$out"
shopt -s nullglob
certs=("$root"/proofs/certificates/*.cert)
[ ${#certs[@]} -gt 0 ] || { echo "regenerate-certificates.sh: no committed certificate" >&2; exit 2; }
cd "$root"  # the command as docs/certificate.md writes it, from the repository root
for cert in "${certs[@]}"; do
  set_name="$(basename -- "$cert" .cert)"
  "$exe" bounds "data/params/$set_name.toml" --reference "data/bounds/$set_name.toml" \
    --certificate "$out/$set_name.cert" > /dev/null
  echo "wrote $out/$set_name.cert"
done
