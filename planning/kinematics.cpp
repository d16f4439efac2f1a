// placeholder: implemented by its issue's work
