# Sourced by tests/valgrind/run.sh and scripts/soak.sh: builds the C harness and reads the
# GUID and value references from modelDescription/modelDescription.xml.
XML=modelDescription/modelDescription.xml
HARNESS=${HARNESS:-${CARGO_TARGET_DIR:-target}/fmu-harness}
gcc -O1 -g -Wall -Wextra -o "$HARNESS" tests/valgrind/harness.c -ldl -lm
GUID=$(sed -n 's/.* guid="\([^"]*\)".*/\1/p' "$XML" | head -1)
vr_of() { sed -n "s/.*ScalarVariable name=\"$1\" valueReference=\"\([0-9]*\)\".*/\1/p" "$XML"; }
# outputs: every Real output (the Boolean mesh.contactLoss is left out)
OUTS=$(awk '/<ScalarVariable/ { vr = ""; out = 0; if (match($0, /valueReference="[0-9]+"/)) vr = substr($0, RSTART + 16, RLENGTH - 17); out = ($0 ~ /causality="output"/) }
            /<Real/ && out && vr != "" { printf ",%s", vr; out = 0 }' "$XML")
VRS="$(vr_of output.loadTorque),$(vr_of stage1.meshForce),$(vr_of stage2.meshForce),$(vr_of boundary.torsion)$OUTS"
