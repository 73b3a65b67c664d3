#!/bin/sh
# The cache folder has a limit and a command (issue 33): every read marks a file used, a run
# trims the folder to output.cache_limit_mb by removing the least recently used files (never its
# own), and `tensorloom cache list|size|clear` shows and empties it.
#   cache_command.sh TENSORLOOM SCENES_DIR
set -eu
T=$1 SCENES=$2
C=cache_cmd
rm -rf "$C"
A="$SCENES/fig4a-major-even.json" B="$SCENES/fig6a-both-eigenvalue-colour.json"
"$T" render "$A" --cache-dir "$C" --size 48x0 --spp 1 -q -o cache_cmd.exr
"$T" render "$B" --cache-dir "$C" --size 48x0 --spp 1 -q -o cache_cmd.exr
files=$(ls "$C"/*.bin | wc -l)
[ "$files" -ge 5 ] || { echo "expected the files of two scenes, got $files"; exit 1; }
"$T" cache size --cache-dir "$C" | grep -q "in all" || exit 1
[ "$("$T" cache list --cache-dir "$C" | grep -c '\.bin$')" -eq "$files" ] || exit 1
# Everything an hour old; scene B's run reads its files (marking them used) and trims the
# folder to 1 MB: scene A's files go, B's stay.
touch -d '1 hour ago' "$C"/*.bin
b_files=$(for f in "$C"/*.bin; do echo "$f"; done | sort)
"$T" render "$B" --cache-dir "$C" --size 48x0 --spp 1 -o cache_cmd.exr --set output.cache_limit_mb=1 > cache_cmd.out
grep -q "(from cache)" cache_cmd.out || { cat cache_cmd.out; echo "B not from the cache"; exit 1; }
left=$(ls "$C"/*.bin | wc -l)
[ "$left" -lt "$files" ] || { echo "nothing trimmed ($left of $files left)"; exit 1; }
[ -z "$(find "$C" -name '*.bin' -mmin +30)" ] || { echo "an unused file survived the trim"; exit 1; }
# B again at the limit: its own files are never trimmed, so it still reads all of them.
"$T" render "$B" --cache-dir "$C" --size 48x0 --spp 1 -o cache_cmd.exr --set output.cache_limit_mb=1 > cache_cmd.out
grep -q "(from cache)" cache_cmd.out || { echo "the run's own files were trimmed"; exit 1; }
# clear: every cache file and leftover temporary; the folder's other files stay.
echo partial > "$C/phase-0123456789abcdef.bin.tmp-1"
echo mine > "$C/notes.txt"
"$T" cache clear --cache-dir "$C" | grep -q "removed" || exit 1
[ -z "$(ls "$C" | grep -v notes.txt)" ] || { ls "$C"; echo "clear left files"; exit 1; }
[ -f "$C/notes.txt" ] || exit 1
status=0
"$T" cache shrink --cache-dir "$C" 2> cache_cmd.err || status=$?
[ "$status" -eq 2 ] || { echo "an unknown action exits $status, not 2"; exit 1; }
echo cache-command-ok
