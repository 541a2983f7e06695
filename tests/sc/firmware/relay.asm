/* Board test: the DPRAM protocol (firmware/dpram_protocol.h) without interpolation. On every
 * timer tick (IRQ2, edge) the ISR takes one block from the block ring and posts one sample whose
 * position is the block's end point and whose speed is F; when all NBLOCKS blocks are consumed it
 * reports DP_ST_DONE. The mailbox ISR (IRQ1, INT_R, level) latches the host's command; MAIN
 * boots, waits for DP_CMD_START, reads F and NBLOCKS under the parameter semaphore and sleeps. */
#include "dpram_protocol.h"
#define DP(w) (DP_DSP_BASE + (w))
#define SEM_PARAMS DP(DP_SEM_WINDOW + DP_SEM_PARAMS)
#define IRQ2_VECTOR JUMP timer_isr; NOP; NOP; NOP;
#define IRQ1_VECTOR JUMP mailbox_isr; NOP; NOP; NOP;
#include "vectors.inc"

.SEGMENT/DM seg_dmda;
.VAR v_state = DP_ST_BOOT;
.VAR v_cmd = 0;
.VAR v_feed = 0;
.VAR v_nblocks = 0;
.VAR v_blk_rd = 0;
.VAR v_smp_wr = 0;
.ENDSEG;

.SEGMENT/PM seg_pmco;
start:
        M4 = 1;
        R0 = 0;
        DM(DP(DP_MAGIC)) = R0;
        DM(DP(DP_ERROR)) = R0; DM(DP(DP_ERROR_ARG)) = R0; DM(DP(DP_UNDERRUNS)) = R0;
        DM(DP(DP_TICKS_LO)) = R0; DM(DP(DP_TICKS_HI)) = R0;
        DM(DP(DP_BLK_RD)) = R0; DM(DP(DP_SMP_WR)) = R0;
        R0 = DP_BLK_RING_BASE;  DM(DP(DP_BLK_BASE)) = R0;
        R0 = DP_BLK_RING_SLOTS; DM(DP(DP_BLK_SLOTS)) = R0;
        R0 = DP_SMP_RING_BASE;  DM(DP(DP_SMP_BASE)) = R0;
        R0 = DP_SMP_RING_SLOTS; DM(DP(DP_SMP_SLOTS)) = R0;
        R0 = DP_VERSION_VALUE;  DM(DP(DP_VERSION)) = R0;
        R0 = DP_ST_READY; DM(v_state) = R0; DM(DP(DP_STATUS)) = R0;
        R0 = DP_MAGIC_VALUE;    DM(DP(DP_MAGIC)) = R0;
        R0 = DP_NOTE_READY;     DM(DP(DP_MBOX_TO_HOST)) = R0;
        BIT SET MODE2 0x4;                  /* IRQ2E: the timer pulse is an edge */
        BIT SET IMASK 0xC0;                 /* IRQ2I, IRQ1I */
        BIT SET MODE1 0x1000;               /* IRPTEN */
wait_start:
        IDLE;
        R0 = DM(v_cmd);
        R1 = DP_CMD_START;
        COMP(R0, R1);
        IF NE JUMP wait_start;
        R1 = 0;
        DM(SEM_PARAMS) = R1;                /* request */
take:   R1 = DM(SEM_PARAMS);
        R1 = FEXT R1 BY 0:1;
        IF NOT SZ JUMP take;                /* 0 = owned */
        R0 = DM(DP(DP_PAR_FEED));
        DM(v_feed) = R0;
        R0 = DM(DP(DP_PAR_NBLOCKS_LO));
        R1 = DM(DP(DP_PAR_NBLOCKS_HI));
        R0 = R0 OR LSHIFT R1 BY 16;
        DM(v_nblocks) = R0;
        R1 = 1;
        DM(SEM_PARAMS) = R1;                /* release */
        R0 = DP_ST_MOVING; DM(v_state) = R0; DM(DP(DP_STATUS)) = R0;
sleep:  IDLE;
        JUMP sleep;

timer_isr:
        R8 = DM(v_state);
        R9 = DP_ST_MOVING;
        COMP(R8, R9);
        IF NE JUMP isr_out;
        R8 = DM(v_blk_rd);
        R9 = DM(v_nblocks);
        COMP(R8, R9);
        IF EQ JUMP finished;
        R9 = DM(DP(DP_BLK_WR));
        R9 = R9 - R8;
        R9 = FEXT R9 BY 0:16;               /* blocks waiting, mod 65536 */
        IF SZ JUMP isr_out;
        R9 = DP_BLK_RING_SLOTS - 1;         /* block slot: base + 6 (blk_rd mod slots) */
        R9 = R8 AND R9;
        R10 = R9 + R9;
        R9 = R10 + R9;
        R9 = R9 + R9;
        R10 = DP(DP_BLK_RING_BASE);
        R9 = R9 + R10;
        I4 = R9;
        R11 = DM(v_smp_wr);                 /* sample slot: base + 8 (smp_wr mod slots) */
        R10 = DP_SMP_RING_SLOTS - 1;
        R10 = R11 AND R10;
        R10 = LSHIFT R10 BY 3;
        R12 = DP(DP_SMP_RING_BASE);
        R10 = R10 + R12;
        I5 = R10;
        LCNTR = DP_BLK_WORDS, DO copy UNTIL LCE;
            R12 = DM(I4, M4);
copy:       DM(I5, M4) = R12;
        R12 = DM(v_feed);
        DM(I5, M4) = R12;                   /* v = F */
        R11 = R11 + 1;
        DM(I5, M4) = R11;                   /* tick number */
        DM(v_smp_wr) = R11;
        R8 = R8 + 1;
        DM(v_blk_rd) = R8;
        DM(DP(DP_BLK_RD)) = R8;
        DM(DP(DP_SMP_WR)) = R11;
        DM(DP(DP_TICKS_LO)) = R11;
        R12 = LSHIFT R11 BY -16;
        DM(DP(DP_TICKS_HI)) = R12;
        R12 = DP_NOTE_SAMPLES;
        DM(DP(DP_MBOX_TO_HOST)) = R12;
isr_out:
        RTI;
finished:
        R9 = DP_ST_DONE;
        DM(v_state) = R9;
        DM(DP(DP_STATUS)) = R9;
        R9 = DP_NOTE_DONE;
        DM(DP(DP_MBOX_TO_HOST)) = R9;
        RTI;

mailbox_isr:
        R13 = DM(DP(DP_MBOX_TO_DSP));       /* clears INT_R */
        R14 = 0xFFFF;
        R13 = R13 AND R14;
        DM(v_cmd) = R13;
        RTI;
.ENDSEG;
