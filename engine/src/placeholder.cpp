// placeholder so the target exists; replaced as the module grows
namespace sinew { namespace engine_detail { int placeholder() { return 0; } } }
