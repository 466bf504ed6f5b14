def x_right_sixty_yellow_flash_back():
    """Turn right 60 deg, one short yellow flash, turn back."""
    rotate(angle=-math.radians(60))
    set_leds(color="yellow", duration=0.5)
    wait(seconds=0.8)
    rotate(angle=math.radians(60))
