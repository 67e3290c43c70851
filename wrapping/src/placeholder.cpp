// placeholder so the target exists; replaced as the module grows
namespace sinew { namespace wrapping_detail { int placeholder() { return 0; } } }
