def d_flash_pink_4x_then_dark(times: int = 4):
    """Four short pink flashes; each turns itself off."""
    for i in range(times):
        set_light(color="pink", pattern="solid", duration=0.4)
        wait(seconds=0.7)
