#!/usr/bin/env bash
# Writes docs/cli.md's command sections again from the build's --help, the
# page's prose before "## The commands" kept as it is:
#   bash tools/cli_doc.sh [build/tools/traction]
# The test cli.docs_list_every_option fails when the page and --help part;
# this is how a new command or option gets onto the page.
set -euo pipefail
cd "$(dirname "$0")/.."
traction=${1:-build/tools/traction}
doc=docs/cli.md
head=$(sed '/^## The commands$/q' "$doc")
{
  printf '%s\n\n' "$head"
  # Every command `traction help` lists, in its order.
  "$traction" help | sed -n 's/^  \([a-z][a-z-]*\)  *\(.*\)$/\1\t\2/p' | while IFS=$'\t' read -r name summary; do
    [ "$name" = help ] && continue
    printf '### `traction %s`: %s\n\n```\n' "$name" "$summary"
    "$traction" "$name" --help
    printf '```\n\n'
  done
} > "$doc.new"
mv "$doc.new" "$doc"
echo "$doc: $(grep -c '^### ' "$doc") commands"
