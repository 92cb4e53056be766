"""The README is the front door: short, every page of docs/ reachable from it, no dead link
or anchor anywhere in the Markdown, and its timing claims given as ranges with the command
that measured them."""

import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
README = ROOT / "README.md"
PAGES = [README, *sorted((ROOT / "docs").glob("*.md"))]
LINK = re.compile(r"!?\[[^\]]*\]\(([^)\s]+)\)")


def anchors(page: Path) -> set[str]:
    """GitHub's anchors of a page's headings: lower case, punctuation but - and _ dropped,
    spaces as hyphens."""
    found = set()
    in_code = False
    for line in page.read_text().splitlines():
        if line.startswith("```"):
            in_code = not in_code
        match = re.match(r"#{1,6} (.*)", line)
        if match and not in_code:
            found.add(re.sub(r"[^\w\- ]", "", match.group(1).strip().lower()).replace(" ", "-"))
    return found


def links(page: Path) -> list[str]:
    text = re.sub(r"```.*?```", "", page.read_text(), flags=re.S)
    return [target for target in LINK.findall(text) if not re.match(r"[a-z]+:", target)]


def test_the_readme_is_short():
    assert len(README.read_text().splitlines()) <= 250


@pytest.mark.parametrize("page", PAGES, ids=lambda p: p.name)
def test_every_link_and_anchor_resolves(page):
    dead = []
    for target in links(page):
        path, _, anchor = target.partition("#")
        file = (page.parent / path).resolve() if path else page
        if not file.exists():
            dead.append(target)
        elif anchor and file.suffix == ".md" and anchor not in anchors(file):
            dead.append(target)
    assert not dead, f"{page.name}: {dead}"


def test_every_page_of_docs_is_reachable_from_the_readme():
    reached, frontier = {README}, [README]
    while frontier:
        page = frontier.pop()
        for target in links(page):
            file = (page.parent / target.partition("#")[0]).resolve() if target.partition("#")[0] else page
            if file.suffix == ".md" and file.exists() and file not in reached:
                reached.add(file)
                frontier.append(file)
    assert set(PAGES) <= reached, sorted(p.name for p in set(PAGES) - reached)


def test_the_readmes_timing_claims_are_ranges_with_their_command():
    """A claim that something took some minutes is a range (`A to B`) of runs, in a
    paragraph that names the command in backticks."""
    for paragraph in README.read_text().split("\n\n"):
        flat = " ".join(paragraph.split())
        if not re.search(r"\btook\b", flat):
            continue
        duration = r"\d+ min(?: \d+ s)?"
        assert re.search(rf"took {duration} to {duration}", flat), flat
        assert re.search(r"`[^`]*(scripts/|\.ci/run|smc-cosim)[^`]*`", flat), flat
