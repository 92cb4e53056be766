/* QEMU's MPS2 boards (mps2-an386, mps2-an500): 4 MiB of code memory and 4 MiB of RAM */
MEMORY
{
  FLASH : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   : ORIGIN = 0x20000000, LENGTH = 4M
}
