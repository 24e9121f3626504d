// The program iceplan_<stage>_floor links every object of one stage into (CMakeLists.txt,
// iceplan_add_stage): it calls nothing, so the link fails only where the stage needs a symbol
// that the stages below it do not define.
int main() { return 0; }
