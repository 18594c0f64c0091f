#!/usr/bin/env bash
# cli_manpage.sh - man/hevsim.1 and `hevsim help` say the same: the same
# commands, and the same exit statuses 0-3 of the contract (README "Exit
# status", docs/reliability.md).
set -u
BIN=${1:?usage: cli_manpage.sh path/to/hevsim}
MAN=man/hevsim.1
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }

help=$("$BIN" help 2>&1)
cmds_help=$(echo "$help" | sed -n 's/^  hevsim \([a-z]*\).*/\1/p' | sort -u)
cmds_man=$(sed -n '/^\.SH COMMANDS/,/^\.SH /p' "$MAN" | sed -n 's/^\.B \([a-z][a-z]*\).*/\1/p' | sort -u)
[ -n "$cmds_help" ] || fail "no commands in 'hevsim help'"
[ "$cmds_help" = "$cmds_man" ] ||
    fail "commands differ: help [$(echo $cmds_help)] man [$(echo $cmds_man)]"
codes_help=$(echo "$help" | sed -n '/^Exit status/,$p' | sed -n 's/^  \([0-9]\)  .*/\1/p' | tr '\n' ' ')
codes_man=$(sed -n '/^\.SH EXIT STATUS/,/^\.SH /p' "$MAN" | sed -n 's/^\.B \([0-9]\)$/\1/p' | tr '\n' ' ')
[ "$codes_help" = "0 1 2 3 " ] || fail "help's exit statuses: '$codes_help'"
[ "$codes_man" = "$codes_help" ] || fail "exit statuses differ: help '$codes_help' man '$codes_man'"
# every status the man page names is one the tool gives: 2 for a bad option, 3 for a limit
"$BIN" run seed-series --cycle udds --soc '' > /dev/null 2>&1; [ $? -eq 2 ] || fail "bad option is not 2"
"$BIN" cycle udds --dt 1e-9 > /dev/null 2>&1; [ $? -eq 3 ] || fail "a resource limit is not 3"
if command -v groff > /dev/null; then
    out=$(groff -man -Tutf8 -ww "$MAN" 2>&1 > /dev/null)
    [ -z "$out" ] || fail "groff warns: $out"
fi

[ $fails -eq 0 ] && echo "cli_manpage: all checks passed"
exit $fails
