def v_red_yellow_green_fifty_cm_each():
    """Slower legs, the light off once the drive is over."""
    for colour in ["red", "yellow", "green"]:
        set_light(color=colour, brightness=0.8)
        move_forward(distance=0.5, speed=0.3)
    wait(seconds=0.3)
    set_light(color="green", pattern="off")
