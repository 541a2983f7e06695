// Rounded integer square root of the segment processor (contract §3), one result bit per clock:
// r = floor(sqrt(s)) by the digit-by-digit method (two radicand bits per step), then
// l = r + 1 if s - r^2 > r, else r. The remainder of the method is exactly s - r^2.
// s <= 3 * 32767^2 under the block limit, so l <= 56754 fits 16 bits.
`default_nettype none

module bdda_isqrt (
    input  wire        clk,
    input  wire        rst,
    input  wire        start,  // load s and begin (only while !busy)
    input  wire [31:0] s,
    output wire        busy,
    output reg         done,   // one clock; l is valid from then until the next start
    output wire [15:0] l
);
  reg  [31:0] radicand;  // bits of s not yet brought down, top first
  reg  [15:0] root;  // the root of the bits brought down so far
  reg  [16:0] rem;  // their remainder, <= 2 * root
  reg  [ 4:0] steps;  // steps left
  // Before the last step root < 2^15, so rem < 2^16 and {rem[15:0], 2 bits} loses nothing.
  wire [17:0] rem_in = {rem[15:0], radicand[31:30]};
  wire [17:0] trial = {root, 2'b01};  // 4 * root + 1
  wire        take = rem_in >= trial;
  // The true difference is below 2^17 (it is the next remainder), so 17 bits compute it exactly.
  wire [16:0] rem_taken = rem_in[16:0] - trial[16:0];

  assign busy = steps != 5'd0;
  assign l = root + {15'd0, rem > {1'b0, root}};

  always @(posedge clk) begin
    done <= 1'b0;
    if (rst) begin
      steps <= 5'd0;
      root  <= 16'd0;
      rem   <= 17'd0;
    end else if (busy) begin
      radicand <= {radicand[29:0], 2'b00};
      root     <= {root[14:0], take};
      rem      <= take ? rem_taken : rem_in[16:0];
      steps    <= steps - 5'd1;
      if (steps == 5'd1) done <= 1'b1;
    end else if (start) begin
      radicand <= s;
      root     <= 16'd0;
      rem      <= 17'd0;
      steps    <= 5'd16;
    end
  end
endmodule

`default_nettype wire
