// Shadow-map pass: depth only; the colour is not written (no colour attachment).
void main() {}
