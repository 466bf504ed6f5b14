def d_flash_pink_4x_then_dark(times: int = 4):
    """Four short pink flashes of the LEDs; each turns itself off."""
    for i in range(times):
        set_leds(color="pink", pattern="solid", duration=0.4)
        wait(seconds=0.7)
