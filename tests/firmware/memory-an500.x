/* QEMU's mps2-an500 (Cortex-M7 with a double-precision FPU): 4 MB of ZBT
   SSRAM1 at 0x0, where the board boots from and `-kernel` loads the image,
   4 MB of ZBT SSRAM2/3 at 0x2000_0000 and 16 MB of PSRAM at 0x6000_0000,
   unused here. The firmware's figures are read from the ELF's sections, not
   from these sizes. */
MEMORY
{
  FLASH : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   : ORIGIN = 0x20000000, LENGTH = 4M
}
