def f_pink_half_dozen_head_still(flashes: int = 6):
    """Six flashes by hand, on and off, nothing else moving."""
    for i in range(flashes):
        set_light(color="pink", brightness=0.8)
        wait(seconds=0.3)
        lights_off()
        wait(seconds=0.3)
