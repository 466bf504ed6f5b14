def m_scared_jump_back_flash_white():
    """A fast jump back of 40 cm, then two white flashes."""
    move_forward(distance=-0.4, speed=0.8)
    for i in range(2):
        set_light(color="white")
        wait(seconds=0.2)
        lights_off()
        wait(seconds=0.2)
