from oacplan.launch import main

raise SystemExit(main())
