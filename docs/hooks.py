"""MkDocs hook: the parameter reference page, written from ``studies/schema.py`` at every build
(never by hand): every key of the vehicle and track sets with its unit, range and meaning."""

from __future__ import annotations

from mkdocs.structure.files import File

PAGE = "reference/parameters.md"


def _table(kind: str) -> str:
    from studies.parameters import resolve_schema_doc

    rows = ["| key | unit | meaning, range, default |", "|---|---|---|"]
    for key, unit, doc in resolve_schema_doc(kind=kind):
        text = " ".join(doc.split()).replace("|", "\\|")
        rows.append(f"| `{key}` | {unit or '-'} | {text} |")
    return "\n".join(rows)


def parameter_reference() -> str:
    """The page's Markdown."""
    return "\n\n".join([
        "# Parameter reference",
        "Every key of the vehicle and track parameter sets (`studies/data/vehicles/*.yaml`, "
        "`studies/data/tracks/*.yaml`), as `--set` names it (`vehicle.<key>`, `track.<key>`), "
        "with its unit and admissible range. Generated from `studies/schema.py` at every build "
        "of these pages: the schema is the one source of truth, and the loader refuses what it "
        "does not admit.",
        "## Vehicle sets", _table("vehicles"),
        "## Track sets", _table("tracks")]) + "\n"


def on_files(files, config):
    """Add the generated page to the site's files."""
    files.append(File.generated(config, PAGE, content=parameter_reference()))
    return files
