// PLACEHOLDER: moro-cli-map, the map-picture helper (being written in the same change).
int main() { return 70; }
