"""The user guides under docs/ build as a site without a warning (a broken link, a missing anchor or
a page left out of the nav fails), the Configuration guide names every setting, and the relative
links of the Markdown files outside the site (the README, the model cards, the reports) resolve."""
from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

from service.settings import Settings
from toolcheck import tool_unavailable

ROOT = Path(__file__).resolve().parents[2]
CONFIGURATION = ROOT / "docs" / "guides" / "configuration.md"
# Markdown outside docs/ that links to files: mkdocs checks what is inside.
OUTSIDE_THE_SITE = ["README.md", "web/README.md", "deploy/README.md", "model_store/*/*/MODEL_CARD.md",
                    "reports/*/REPORT.md"]
LINK = re.compile(r"\]\(([^)\s]+)\)")


def test_the_guides_build_with_mkdocs_strict(tmp_path):
    try:
        import mkdocs  # noqa: F401  (the test extras install it)
    except ImportError:
        tool_unavailable("mkdocs is not installed: pip install -e '.[test]'")
    result = subprocess.run([sys.executable, "-m", "mkdocs", "build", "--strict", "--config-file",
                             str(ROOT / "mkdocs.yml"), "--site-dir", str(tmp_path / "site")],
                            cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stdout + result.stderr
    assert "WARNING" not in result.stderr, result.stderr
    assert (tmp_path / "site" / "guides" / "configuration" / "index.html").is_file()


def test_the_configuration_guide_names_every_setting():
    table = CONFIGURATION.read_text()
    named = {name.lower() for name in re.findall(r"^\| `([A-Z_]+)`(?:, `([A-Z_]+)`)?", table, re.M) for name in name if name}
    missing = sorted(set(Settings.model_fields) - named)
    assert not missing, f"docs/guides/configuration.md lacks {', '.join(f'BODYFORMER_{m.upper()}' for m in missing)}"
    unknown = sorted(named - set(Settings.model_fields))
    assert not unknown, f"docs/guides/configuration.md names settings Settings does not have: {unknown}"


def test_links_outside_the_site_resolve():
    broken = []
    for pattern in OUTSIDE_THE_SITE:
        for page in sorted(ROOT.glob(pattern)):
            for target in LINK.findall(page.read_text()):
                if re.match(r"[a-z]+:", target) or target.startswith("#"):
                    continue  # a URL or an anchor on the same page
                if not (page.parent / target.split("#")[0]).exists():
                    broken.append(f"{page.relative_to(ROOT)}: {target}")
    assert not broken, "\n".join(broken)
