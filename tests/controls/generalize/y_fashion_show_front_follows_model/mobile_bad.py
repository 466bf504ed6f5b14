def y_fashion_show_front_follows_model():
    """Follows the model with its head only (wrong: the body does not turn)."""
    for i in range(100):
        p = nearest_person()
        if p is not None:
            look_at_person(person=p, speed=2.0)
        wait(seconds=0.05)
