def b_police_red_blue(times: int = 3, on_s: float = 0.3, off_s: float = 0.2):
    """Red flash, blue flash, three rounds, with a short dark gap after each flash."""
    for i in range(times):
        set_light(color="red", pattern="solid", brightness=1.0)
        wait(seconds=on_s)
        lights_off()
        wait(seconds=off_s)
        set_light(color="blue", pattern="solid", brightness=1.0)
        wait(seconds=on_s)
        lights_off()
        wait(seconds=off_s)
