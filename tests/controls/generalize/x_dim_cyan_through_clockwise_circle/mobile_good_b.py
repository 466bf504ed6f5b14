def x_dim_cyan_through_clockwise_circle():
    """Cyan at 0.3 through two slower half turns, kept on after."""
    set_light(color="cyan", brightness=0.3)
    wait(seconds=0.2)
    rotate(angle=-math.pi, speed=0.8)
    rotate(angle=-math.pi, speed=0.8)
    wait(seconds=0.5)
