def d_full_circle_clockwise_then_beep(quarters: int = 4):
    """Four quarter turns to the right with a white glow while spinning, the light off, then one beep."""
    set_light(color="white", pattern="solid", brightness=0.5)
    for i in range(quarters):
        rotate(angle=-math.pi / 2, speed=1.2)
    lights_off()
    wait(seconds=0.3)
    play_sound(sound="beep")
    wait(seconds=0.3)
