def m_scared_jump_back_flash_white():
    """Two white flashes first, then a step back with translate, crouching a little."""
    for i in range(2):
        set_leds(color="white")
        wait(seconds=0.3)
        leds_off()
        wait(seconds=0.2)
    translate(forward=-0.4, speed=0.8)
    set_body_pose(height=-0.08)
