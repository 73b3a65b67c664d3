#!/bin/sh
# `tensorloom compare` as a regression suite calls it (issue 35, its first part): the same
# render on 1 and 2 threads is the same (exit 0); another spp differs in colour only (exit 1,
# the colour channels marked, --json says so); other sizes cannot be compared (exit 2).
#   compare_command.sh TENSORLOOM SCENES_DIR
set -eu
T=$1 SCENES=$2
S="$SCENES/fig4a-major-even.json"
for v in "a 96x0 --threads=2" "b 96x0 --threads=1" "c 96x0 --spp=1" "d 64x0 -q"; do
  set -- $v
  "$T" render "$S" --size "$2" --cache-dir cmp_cache -q -o "cmp_$1.exr" "$3"
done
"$T" compare cmp_a.exr cmp_b.exr > cmp.out || { cat cmp.out; echo "1 and 2 threads differ"; exit 1; }
grep -q "^same" cmp.out
status=0; "$T" compare cmp_a.exr cmp_c.exr > cmp.out || status=$?
[ "$status" -eq 1 ] || { echo "another spp: exit $status, not 1"; exit 1; }
grep -q "^R .*DIFFERS" cmp.out && ! grep -q "^tauR .*DIFFERS" cmp.out
status=0; "$T" compare cmp_a.exr cmp_c.exr --json > cmp.json || status=$?
[ "$status" -eq 1 ]
python3 -c "
import json; j = json.load(open('cmp.json'))
assert not j['same'] and not j['channels']['R']['passes'] and j['channels']['cell.id']['passes']"
"$T" compare cmp_a.exr cmp_c.exr --colour-tolerance 1 > /dev/null  # loose enough: the same
# --diff: a picture of the differences, as large as the images; not black where they differ.
rm -f cmp_diff.png
status=0; "$T" compare cmp_a.exr cmp_c.exr --diff cmp_diff.png > /dev/null || status=$?
[ "$status" -eq 1 ] && test -s cmp_diff.png
oiiotool --info cmp_diff.png | grep -q "96 x  *96"
oiiotool cmp_diff.png --printstats | grep -q "Max: *[1-9]"
status=0; "$T" compare cmp_a.exr cmp_c.exr --diff cmp_diff.tif 2> cmp.err || status=$?
[ "$status" -eq 2 ] && grep -q "is a PNG" cmp.err
status=0; "$T" compare cmp_a.exr cmp_d.exr 2> cmp.err || status=$?
[ "$status" -eq 2 ] && grep -q "other sizes" cmp.err
echo compare-command-ok
