from oacplan.cli import main

raise SystemExit(main())
