def x_right_sixty_yellow_flash_back():
    """Face -60 deg by world heading, flash with an explicit off, face the front again."""
    face_heading(heading=-math.pi / 3, speed=0.8)
    set_light(color="yellow", brightness=0.8)
    wait(seconds=0.4)
    lights_off()
    wait(seconds=0.3)
    face_heading(heading=0.0, speed=0.8)
