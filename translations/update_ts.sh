#!/usr/bin/env bash
# Refreshes translations/*.ts from the sources of widgets/ and app/gui/, keeping the translations.
# lupdate's C++ parser does not follow "namespace ballcloth::widgets {", so it names contexts by the
# bare class; Qt looks them up by the qualified class name. Strip the namespaces, run lupdate, put
# them back.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
lupdate="${LUPDATE:-/usr/lib/qt6/bin/lupdate}"
for ts in "$root"/translations/*.ts; do
  sed -i -E 's#<name>ballcloth::(widgets|gui)::([A-Za-z]+)</name>#<name>\2</name>#' "$ts"
  "$lupdate" "$root/widgets" "$root/app/gui" -ts "$ts" -no-obsolete -locations none
  for cls in $(grep -l -E '^class [A-Za-z]+ ' "$root"/app/gui/*.h | xargs grep -h -o -E '^class [A-Za-z]+ ' | awk '{print $2}'); do
    sed -i -E "s#<name>$cls</name>#<name>ballcloth::gui::$cls</name>#" "$ts"
  done
  sed -i -E 's#<name>([A-Z][A-Za-z]+)</name>#<name>ballcloth::widgets::\1</name>#; s#<name>ballcloth::widgets::AboutDialog</name>#<name>AboutDialog</name>#' "$ts"
done
