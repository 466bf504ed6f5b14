def h_left_blue_right_pink():
    """A smaller, slower look each way with dimmer colours; the pink stays on at the end."""
    set_light(color="blue", brightness=0.6)
    pan_head(angle=0.5, speed=1.0)
    wait(seconds=2.5)
    set_light(color="pink", brightness=0.6)
    pan_head(angle=-0.5, speed=1.0)
    wait(seconds=2.5)
    pan_head(angle=0.0, speed=1.0)
