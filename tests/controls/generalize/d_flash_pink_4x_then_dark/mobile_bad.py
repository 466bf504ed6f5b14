def d_flash_pink_4x_then_dark(times: int = 4):
    """Four pink flashes, then pink left on (wrong: the light is not off afterwards)."""
    for i in range(times):
        set_light(color="pink", pattern="solid", duration=0.4)
        wait(seconds=0.7)
    set_light(color="pink", pattern="solid")
    wait(seconds=1.0)
