#!/usr/bin/env python3
"""Comments that point at docs must point at headings that exist.

Scans src/ and tests/ for citations of a section of docs/design.md or shared/DESIGN.md (the file, a
comma and the heading in quotes: the form
our comments use) and for `docs/<file>` paths, and fails naming each citation whose
heading or file is missing. A heading matches when one of the file's headings starts with it (a
citation may shorten "Replays (`.rlr`, format version 2)" to "Replays").
Usage: check_references.py REPO_ROOT
"""
import pathlib
import re
import sys

root = pathlib.Path(sys.argv[1])
docs = {
    "docs/design.md": root / "docs" / "design.md",
    "shared/DESIGN.md": root.parent / "shared" / "DESIGN.md",
}
headings = {}
for name, path in docs.items():
    if path.exists():
        headings[name] = [re.sub(r"^#+\s*", "", line).strip()
                          for line in path.read_text(encoding="utf-8").splitlines() if line.startswith("#")]

cite = re.compile(r"(docs/design\.md|shared/DESIGN\.md),\s*[\"']([^\"']+)[\"']")
path_ref = re.compile(r"\bdocs/[\w./-]+\.(?:md|png)")
problems = []
for source in sorted(list((root / "src").rglob("*")) + list((root / "tests").rglob("*"))):
    if source.suffix not in {".h", ".cpp", ".txt", ".cmake", ".py"} or "fuzz/corpus" in str(source):
        continue
    text = source.read_text(encoding="utf-8", errors="replace")
    # Comments wrap: join a citation split over two comment lines.
    joined = re.sub(r"\n\s*(//|#)\s*", " ", text)
    for doc, heading in cite.findall(joined):
        if doc not in headings:
            continue  # shared/ is not beside every checkout.
        if not any(h.startswith(heading) for h in headings[doc]):
            problems.append(f'{source.relative_to(root)}: cites {doc}, "{heading}", which has no such heading')
    for ref in path_ref.findall(joined):
        if not (root / ref).exists():
            problems.append(f"{source.relative_to(root)}: names {ref}, which does not exist")

for p in problems:
    print(p)
print(f"{0 if problems else 1} passed, {1 if problems else 0} failed")
sys.exit(1 if problems else 0)
