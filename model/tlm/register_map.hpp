#pragma once
// The register map shared by the TLM model (model/tlm) and the TLM-to-pin transactor (tb/tlm):
// 32-bit registers, little-endian, word-aligned, one 4-byte access per transaction, and the
// RESULT_BLOCK window that pops whole normals in one burst (docs/tlm.md has every bit).
#include <cstdint>

namespace normgen::tlm_model {

namespace reg {
constexpr std::uint32_t id = 0x00;            // RO  id_value
constexpr std::uint32_t config_widths = 0x04; // RO  [7:0] W, [15:8] C, [23:16] counter-14 width
constexpr std::uint32_t config_variant = 0x08;// RO  one bit per switch (variant_bits)
constexpr std::uint32_t fifo_depth = 0x0C;    // RO  capacity of the result FIFO, normals
constexpr std::uint32_t control = 0x10;       // WO  control_bits
constexpr std::uint32_t status = 0x14;        // RO  status_bits, [31:16] FIFO level
constexpr std::uint32_t strobes = 0x18;       // RO  normals strobed on 34 since the last START
constexpr std::uint32_t done = 0x1C;          // RO  stalls until the line is over, then = strobes
constexpr std::uint32_t n0_base = 0x20;       // RW  N(0) X,Y,Z: LO/HI pairs (pins 16, 18, 20)
constexpr std::uint32_t n1_base = 0x38;       // RW  N(1) X,Y,Z: LO/HI pairs (pins 17, 19, 21)
constexpr std::uint32_t cos_lo = 0x50;        // RW  cos phi (pin 22), C-bit unsigned
constexpr std::uint32_t cos_hi = 0x54;
constexpr std::uint32_t count = 0x58;         // RW  counter-14 value (pin 23)
constexpr std::uint32_t wait_result = 0x5C;  // RO  stalls until the FIFO holds a normal or the line is over; = level
constexpr std::uint32_t result_base = 0x60;  // RO  FIFO head X,Y,Z: LO/HI pairs (pins 24-26)
constexpr std::uint32_t result_index = 0x78;  // RO  pixel index t of the FIFO head
constexpr std::uint32_t registers_end = 0x7C;  // first address past the word registers (0x7C is reserved)
// RO burst window: a read of k records from its start pops the k oldest normals.
constexpr std::uint32_t result_block = 0x80;
constexpr std::uint32_t block_record = 32;  // X, Y, Z, t: four 64-bit little-endian fields
constexpr std::uint32_t block_size = 0x1000;  // at most 128 records per transaction
constexpr std::uint32_t size = result_block + block_size;  // first address past the map

// LO/HI pair of axis `axis` (0 X, 1 Y, 2 Z) of a three-component block.
constexpr std::uint32_t lo(std::uint32_t base, int axis) { return base + 8 * static_cast<std::uint32_t>(axis); }
}  // namespace reg

constexpr std::uint32_t id_value = 0x00018419;  // UA 18419 U

namespace control_bits {
constexpr std::uint32_t start = 1u << 0;  // load the input registers (27-30) and pulse Start (31)
constexpr std::uint32_t reset = 1u << 1;  // pulse reset (33); empty the FIFO, clear sticky bits
constexpr std::uint32_t pop = 1u << 2;  // drop the FIFO head
}  // namespace control_bits

namespace status_bits {
constexpr std::uint32_t busy = 1u << 0;  // pin 35
constexpr std::uint32_t line_active = 1u << 1;  // START accepted and 35 not yet fallen
constexpr std::uint32_t fifo_not_empty = 1u << 2;
constexpr std::uint32_t fifo_overflow = 1u << 3;  // sticky: a normal was strobed into a full FIFO
constexpr std::uint32_t fifo_underflow = 1u << 4;  // sticky: RESULT read or POP with the FIFO empty, or a short burst
constexpr std::uint32_t start_refused = 1u << 5;  // sticky: START while a line was active or 35 = 1
constexpr std::uint32_t config_error = 1u << 6;  // the configuration has no working control unit
constexpr std::uint32_t timeout = 1u << 7;  // sticky: the device never ended the line
constexpr int fifo_level_shift = 16;  // level saturates at 0xFFFF
}  // namespace status_bits

namespace variant_bits {
constexpr std::uint32_t carry_in = 1u << 0;  // OP1: adders' carry-in 1
constexpr std::uint32_t rounding_nearest = 1u << 1;  // OP2
constexpr std::uint32_t counter_load_n2 = 1u << 2;  // OP9: the set-up loads n-2 (else n-3)
constexpr std::uint32_t start_falling = 1u << 3;  // OP6: Start's falling edge sets flip-flop 39
constexpr std::uint32_t ff_set_grounded = 1u << 4;  // OP3
constexpr std::uint32_t ff41_from_qn = 1u << 5;  // OP4
constexpr std::uint32_t mux_text = 1u << 6;  // OP5
constexpr std::uint32_t pin27_claim = 1u << 7;  // OP8
}  // namespace variant_bits

}  // namespace normgen::tlm_model
