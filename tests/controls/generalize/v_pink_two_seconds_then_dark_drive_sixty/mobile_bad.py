def v_pink_two_seconds_then_dark_drive_sixty():
    """Keeps the pink light on while driving and switches it off only at the end."""
    set_light(color="pink")
    wait(seconds=2.0)
    move_forward(distance=0.6)
    lights_off()
