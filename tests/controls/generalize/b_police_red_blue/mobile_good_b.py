def b_police_red_blue(rounds: int = 3, each: float = 0.5):
    """Switch straight from red to blue and back, like a police light, three rounds, then turn off."""
    for i in range(rounds):
        set_light(color="red", pattern="solid", brightness=0.9)
        wait(seconds=each)
        set_light(color="blue", pattern="solid", brightness=0.9)
        wait(seconds=each)
    lights_off()
