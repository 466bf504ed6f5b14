def k_red_four_seconds_then_off():
    """Red on, wait four seconds, switch it off by hand."""
    set_light(color="red", brightness=0.8)
    wait(seconds=4.0)
    lights_off()
