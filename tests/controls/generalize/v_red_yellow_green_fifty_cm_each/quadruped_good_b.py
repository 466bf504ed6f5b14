def v_red_yellow_green_fifty_cm_each():
    """Slower legs, the light off once the drive is over."""
    for colour in ["red", "yellow", "green"]:
        set_leds(color=colour, brightness=0.8)
        walk(distance=0.5, speed=0.3)
    wait(seconds=0.3)
    set_leds(color="green", pattern="off")
