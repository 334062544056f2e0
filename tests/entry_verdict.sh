#!/bin/sh
# entry_verdict.sh VERDICT [OUTPUT]: one entry of a batch fixture
# (batch_fixture.cmake), which judged the entry and wrote VERDICT: `ok`, or
# what failed. Passes on `ok`; otherwise prints what the check printed
# (OUTPUT, when given and there) and the verdict, and fails. A shell with
# builtins only on the passing path, not CMake: the suite runs this ~650 times.
verdict=$1
if [ ! -f "$verdict" ]; then
  echo "no verdict for this entry ($verdict): its fixture did not judge it"
  exit 1
fi
read -r first <"$verdict"
[ "$first" = ok ] && exit 0
if [ -n "${2:-}" ] && [ -f "$2" ]; then
  cat "$2"
fi
cat "$verdict"
exit 1
