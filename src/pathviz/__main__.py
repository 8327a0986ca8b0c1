"""``python -m pathviz`` runs the command line."""

from pathviz.cli import main

raise SystemExit(main())
