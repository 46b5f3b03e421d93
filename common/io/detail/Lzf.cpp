#include "io/detail/Lzf.hpp"

namespace ariadne::io::detail {

bool LzfDecompress(std::string_view in, std::size_t expected_size,
                   std::vector<unsigned char>& out) {
    // LZF stream: a control byte c < 32 starts a literal run of c + 1 bytes; otherwise the top
    // 3 bits give a length (7 = extended by the next byte), and the low 5 bits plus the next
    // byte an offset back into the output; the match copies length + 2 bytes.
    out.assign(expected_size, 0);
    const auto* ip = reinterpret_cast<const unsigned char*>(in.data());
    const unsigned char* const in_end = ip + in.size();
    std::size_t op = 0;
    while (ip < in_end) {
        std::size_t ctrl = *ip++;
        if (ctrl < 32) {
            const std::size_t run = ctrl + 1;
            if (op + run > expected_size || ip + run > in_end) return false;
            for (std::size_t i = 0; i < run; ++i) out[op++] = *ip++;
            continue;
        }
        std::size_t len = ctrl >> 5;
        std::size_t back = (ctrl & 0x1f) << 8;
        if (ip >= in_end) return false;
        if (len == 7) {
            len += *ip++;
            if (ip >= in_end) return false;
        }
        back += *ip++;
        len += 2;
        if (back + 1 > op || op + len > expected_size) return false;
        std::size_t ref = op - back - 1;
        for (std::size_t i = 0; i < len; ++i) out[op++] = out[ref++];  // may overlap: byte by byte
    }
    return op == expected_size;
}

}  // namespace ariadne::io::detail
