"""rapidlint view: a 3-D page of a simulated run (see rapidlint.view.page)."""
