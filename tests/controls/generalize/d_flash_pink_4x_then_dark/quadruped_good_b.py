def d_flash_pink_4x_then_dark(times: int = 4):
    """Four pink flashes switched on and off by hand, bright, then dark."""
    for i in range(times):
        set_leds(color="pink", pattern="solid", brightness=1.0)
        wait(seconds=0.25)
        leds_off()
        wait(seconds=0.35)
