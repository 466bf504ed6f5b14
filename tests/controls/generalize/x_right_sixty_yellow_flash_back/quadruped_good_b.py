def x_right_sixty_yellow_flash_back():
    """Face -60 deg, flash with an explicit off, face the front again."""
    face_heading(heading=-math.pi / 3, speed=0.7)
    set_leds(color="yellow", brightness=0.7)
    wait(seconds=0.4)
    leds_off()
    wait(seconds=0.3)
    face_heading(heading=0.0, speed=0.7)
