"""Where a diagnostic's code links to: the rule's documentation.

rapidlint has no hosted documentation site, so by default each rule's page is written once per rapidlint version as
a Markdown file in the per-user cache (``rules-<version>/RL204.md``, under the cache's trust rules:
:func:`rapidlint.cache.write_page`) and linked with a ``file:`` URI, which editors open offline. ``initializationOptions.ruleUrl`` (a template with ``{code}`` and ``{name}``) links elsewhere.
"""

from __future__ import annotations

from typing import Any

from rapidlint import __version__
from rapidlint.lsp.convert import path_to_uri


def rule_markdown(rule: Any, registry: Any) -> str:
    """A rule's page: code, name, tier, severity, the plugin it comes from, and its documentation."""
    head = (f"**{rule.code}** `{rule.name}` — {rule.tier.value} tier, {rule.severity.value}"
            f" (plugin {registry.plugin_of(rule)})")
    return f"{head}\n\n{rule.summary}\n\n{rule.documentation()}".rstrip() + "\n"


class RuleDocs:
    def __init__(self, registry: Any, template: str | None = None):
        self.registry = registry
        self.template = template if isinstance(template, str) and "{code}" in template else None
        self._hrefs: dict[str, str | None] = {}

    def href(self, code: str) -> str | None:
        if code in self._hrefs:
            return self._hrefs[code]
        rule = self.registry.by_code.get(code)
        href = None
        if rule is not None:
            if self.template is not None:
                href = self.template.format(code=rule.code, name=rule.name)
            else:
                href = self._write(rule)
        self._hrefs[code] = href
        return href

    def _write(self, rule: Any) -> str | None:
        from rapidlint.cache import write_page

        path = write_page(f"rules-{__version__}", f"{rule.code}.md", rule_markdown(rule, self.registry))
        return None if path is None else path_to_uri(path)
