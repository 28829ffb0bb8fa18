# CTest registers each Catch2 TEST_CASE by name through a CMake list, where ';' separates entries
# and an unbalanced '[' swallows every following separator: one such name once merged 40 unit
# tests into a single ctest entry that ran none of them. Fails on any TEST_CASE name with ';' or
# with '[' and ']' unbalanced. Usage: check_test_names.sh SOURCE_DIR.
cd "$1/tests" || exit 2
bad=$(grep -rhoE 'TEST_CASE\("[^"]*"' --include='*.cpp' . | sed -E 's/^TEST_CASE\("//; s/"$//' |
    awk '{ o = gsub(/\[/, "["); c = gsub(/\]/, "]"); if (index($0, ";") || o != c) print }')
if [ -n "$bad" ]; then
    echo "test names that break ctest's list of tests:"
    echo "$bad"
    exit 1
fi
echo "all test names are safe for ctest"
