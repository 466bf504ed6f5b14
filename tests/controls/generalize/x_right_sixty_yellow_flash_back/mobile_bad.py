def x_right_sixty_yellow_flash_back():
    """Flashes before turning instead of at the far end."""
    set_light(color="yellow", duration=0.5)
    wait(seconds=0.8)
    rotate(angle=-math.radians(60))
    rotate(angle=math.radians(60))
